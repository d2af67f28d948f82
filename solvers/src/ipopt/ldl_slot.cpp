#include "ldl_slot.hpp"

#include <algorithm>
#include <atomic>
#include <climits>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <vector>

#include <HSLLoader.h>

#include "ldl/kkt_ldl.hpp"
#include "ldl/symbolic.hpp"

// MA27's calling convention, as Ipopt's Ma27TSolverInterface uses it: the analysis hands on
// only IKEEP (3 N ints) and NSTEPS, so the elimination order lives in IKEEP, with an id for the
// analysis after it (the symbolic work is kept in a small cache by that id); the factorization
// gets the values in A[0, NZ) and keeps everything the solve needs in A[NZ, LA) and IW (IW[0]
// holds NZ, since the solve is not told it). INFO(5) and INFO(6) size A and IW (Ipopt allocates
// five times as much); INFO(1) = -4 / -3 with INFO(2) the size asks for more.

namespace pemo::solvers::detail {

namespace {

using ldl::FactorInfo;
using ldl::FactorStatus;
using ldl::Triplets;

// Room for this many pivots beyond the root clique in the first dense block; the factorization
// asks for more when a system needs it.
constexpr int kDelayedPivots = 64;

// Ipopt sizes A and IW in int, as up to ten times what MA27 asks for (in double, then cast), so
// a larger request is refused: INFO(1) = -7, an error Ipopt reports as a failed step
// computation. It means a dense block of some 14 000 rows; docs/solvers.md says to use MUMPS
// before that.
constexpr long kLargestRequest = INT_MAX / 10;
constexpr ipfint kTooLarge = -7;

// The analyses of the last few patterns, by id. Ipopt factors one pattern every iteration and
// keeps IKEEP as long as the pattern lives, but says nothing when it drops one, so the cache is
// bounded and a pattern whose analysis was evicted is analysed again from IKEEP's order.
class AnalysisCache {
 public:
  std::mutex& mutex() { return mutex_; }

  // The analysis with `id` for the pattern t, made from `order` when it is not (or no longer)
  // here; the caller holds mutex().
  const ldl::Symbolic& get(std::uint64_t id, const Triplets& t, const int* order) {
    for (auto it = entries_.begin(); it != entries_.end(); ++it) {
      if (it->id == id && it->n == t.n && it->nz == t.nz) {
        std::rotate(entries_.begin(), it, it + 1);
        return *entries_.front().symbolic;
      }
    }
    auto symbolic = std::make_unique<ldl::Symbolic>();
    ldl::analyse(t, order, *symbolic);
    entries_.push_front(Entry{id, t.n, t.nz, std::move(symbolic)});
    if (entries_.size() > kEntries) entries_.pop_back();
    return *entries_.front().symbolic;
  }

 private:
  static constexpr std::size_t kEntries = 8;
  struct Entry {
    std::uint64_t id;
    int n, nz;
    std::unique_ptr<ldl::Symbolic> symbolic;
  };
  std::mutex mutex_;
  std::deque<Entry> entries_;
};

AnalysisCache& cache() {
  static AnalysisCache instance;
  return instance;
}

// IKEEP holds 3 N ints: the order in the first N, the analysis id in the next two.
void writeId(ipfint* ikeep, int n, std::uint64_t id) {
  ikeep[n] = static_cast<ipfint>(id & 0x7fffffffu);
  ikeep[n + 1] = static_cast<ipfint>(id >> 31);
}

std::uint64_t readId(const ipfint* ikeep, int n) {
  return std::uint64_t(std::uint32_t(ikeep[n])) |
         (std::uint64_t(std::uint32_t(ikeep[n + 1])) << 31);
}

std::uint64_t newId() {
  static std::atomic<std::uint64_t> next{1};
  return next++;
}

void ma27id(ipfint* icntl, double* cntl) {
  std::fill(icntl, icntl + 30, 0);
  icntl[0] = 6;  // Fortran units for messages, which pemo's version never writes
  icntl[1] = 6;
  cntl[0] = 0.1;  // MA27's default pivot tolerance; Ipopt sets its own (ma27_pivtol)
  cntl[1] = 1.0;
  cntl[2] = 0.0;
}

void ma27ad(ipfint* n, ipfint* nz, const ipfint* irn, const ipfint* icn, ipfint* /*iw*/,
            ipfint* /*liw*/, ipfint* ikeep, ipfint* /*iw1*/, ipfint* nsteps, ipfint* /*iflag*/,
            ipfint* /*icntl*/, double* /*cntl*/, ipfint* info, double* ops) {
  std::fill(info, info + 20, 0);
  *ops = 0;
  if (*n < 1) {
    info[0] = -1;
    return;
  }
  if (*nz < 0) {
    info[0] = -2;
    return;
  }
  const Triplets t{*n, *nz, irn, icn, 1};
  const std::vector<int> order = ldl::amdOrder(t);
  std::copy(order.begin(), order.end(), ikeep);
  const std::uint64_t id = newId();
  writeId(ikeep, *n, id);
  std::lock_guard<std::mutex> lock(cache().mutex());
  const ldl::Symbolic& symbolic = cache().get(id, t, ikeep);
  const ldl::Sizes sizes = ldl::factorSizes(symbolic, std::min(*n, kDelayedPivots));
  if (symbolic.ignored > 0) {
    info[0] = 1;
    info[1] = symbolic.ignored;
  }
  if (*nz + sizes.doubles > kLargestRequest || 1 + sizes.ints > kLargestRequest) {
    info[0] = kTooLarge;
    return;
  }
  info[4] = static_cast<ipfint>(*nz + sizes.doubles);
  info[5] = static_cast<ipfint>(1 + sizes.ints);
  info[2] = info[4];
  info[3] = info[5];
  *nsteps = *n;
}

void ma27bd(ipfint* n, ipfint* nz, const ipfint* irn, const ipfint* icn, double* a, ipfint* la,
            ipfint* iw, ipfint* liw, ipfint* ikeep, ipfint* /*nsteps*/, ipfint* maxfrt,
            ipfint* /*iw1*/, ipfint* /*icntl*/, double* cntl, ipfint* info) {
  std::fill(info, info + 20, 0);
  *maxfrt = *n;  // the solve's W: one double per row
  if (*liw < 1) {
    info[0] = -3;
    info[1] = 1;
    return;
  }
  iw[0] = *nz;
  const Triplets t{*n, *nz, irn, icn, 1};
  const double tolerance = std::clamp(cntl[0], 0.0, 0.5);  // MA27 clamps to 0.5 as well
  std::lock_guard<std::mutex> lock(cache().mutex());
  const ldl::Symbolic& symbolic = cache().get(readId(ikeep, *n), t, ikeep);
  const FactorInfo f =
      ldl::factor(symbolic, a, tolerance, a + *nz, long(*la) - *nz, iw + 1, long(*liw) - 1);
  switch (f.status) {
    case FactorStatus::Ok:
      break;
    case FactorStatus::Singular:
      info[0] = 3;
      info[1] = f.rank;
      break;
    case FactorStatus::NeedMoreDoubles:
      info[0] = *nz + f.required > kLargestRequest ? kTooLarge : -4;
      info[1] = static_cast<ipfint>(std::min(*nz + f.required, kLargestRequest));
      return;
    case FactorStatus::NeedMoreInts:
      info[0] = 1 + f.required > kLargestRequest ? kTooLarge : -3;
      info[1] = static_cast<ipfint>(std::min(1 + f.required, kLargestRequest));
      return;
  }
  info[13] = f.twoByTwo;
  info[14] = f.negative;
}

void ma27cd(ipfint* /*n*/, double* a, ipfint* /*la*/, ipfint* iw, ipfint* /*liw*/, double* w,
            ipfint* /*maxfrt*/, double* rhs, ipfint* /*iw1*/, ipfint* /*nsteps*/, ipfint* /*icntl*/,
            double* /*cntl*/) {
  ldl::solve(a + iw[0], iw + 1, rhs, w);
}

}  // namespace

void installPemoLinearSolver() {
  LSL_setMA27(ma27ad, ma27bd, ma27cd, ma27id);
}

}  // namespace pemo::solvers::detail
