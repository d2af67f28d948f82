#include "pemo/tasks/multi_start.hpp"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <exception>
#include <mutex>
#include <thread>

#include "pemo/core/error.hpp"

namespace pemo::tasks {

TaskSpec startSpec(const TaskSpec& spec, int index) {
  TaskSpec s = spec;
  if (index > 0) {
    s.trajectory.initialPerturbation = spec.starts.perturbation;
    s.trajectory.seed = spec.trajectory.seed + static_cast<unsigned>(index - 1);
  }
  return s;
}

std::vector<TaskResult> solveTasks(std::vector<Task>& tasks,
                                   const std::vector<solvers::SolverOptions>& options, Log& log,
                                   int threads,
                                   const std::function<void(int, const TaskResult&)>& finished) {
  const int n = static_cast<int>(tasks.size());
  if (options.size() != 1 && static_cast<int>(options.size()) != n)
    throw InputError("solveTasks: give one set of solver options, or one per task");
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = std::min(threads, n);

  std::vector<std::unique_ptr<TaskResult>> results(n);
  std::vector<std::exception_ptr> errors(n);
  std::atomic<int> next{0};
  auto work = [&] {
    for (int i = next++; i < n; i = next++) {
      try {
        const auto& o = options.size() == 1 ? options.front() : options[i];
        results[i] = std::make_unique<TaskResult>(solveTask(tasks[i], o, log));
        if (finished) finished(i, *results[i]);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  if (threads <= 1) {
    work();
  } else {
    std::vector<std::thread> workers;
    for (int t = 0; t < threads; ++t) workers.emplace_back(work);
    for (auto& w : workers) w.join();
  }
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  std::vector<TaskResult> out;
  out.reserve(n);
  for (auto& r : results) out.push_back(std::move(*r));
  return out;
}

int bestResult(const std::vector<TaskResult>& results, double tolerance) {
  int best = -1;
  for (int i = 0; i < static_cast<int>(results.size()); ++i)
    if (results[i].success(tolerance) && (best < 0 || results[i].cost < results[best].cost))
      best = i;
  return best;
}

StartRecord startRecord(const TaskSpec& spec, int index, const TaskResult& result) {
  StartRecord r;
  r.index = index;
  r.seed = index > 0 ? spec.trajectory.seed : 0;
  r.perturbation = index > 0 ? spec.trajectory.initialPerturbation : 0.0;
  r.status = solvers::toString(result.solve.status);
  r.success = result.success(spec.verify.tolerance);
  r.objective = result.cost;
  r.finalTime = result.trajectory.finalTime();
  r.iterations = result.iterations;
  r.solveTime = result.solveTime;
  return r;
}

TaskResult solveTaskFromStarts(Task& task, const solvers::SolverOptions& options, Log& log,
                               int threads) {
  const int count = task.spec.starts.count;
  if (count <= 1) return solveTask(task, options, log);
  std::vector<Task> starts;
  starts.reserve(count);
  for (int k = 0; k < count; ++k) {
    starts.push_back(copyTask(task));
    starts.back().spec = startSpec(task.spec, k);
  }
  std::atomic<int> done{0};
  auto report = [&](int k, const TaskResult& r) {
    const auto record = startRecord(starts[k].spec, k, r);
    char line[200];
    std::snprintf(line, sizeof line,
                  "start %d (%d of %d done): %s%s, objective %.10g, %d iterations, %.3f s", k,
                  ++done, count, record.status.c_str(), record.success ? "" : " (not a solution)",
                  record.objective, record.iterations, record.solveTime);
    log.progress(line);
  };
  // Each start's progress says which start it is, so a watcher can keep them apart.
  std::vector<solvers::SolverOptions> perStart(static_cast<std::size_t>(count), options);
  if (options.onIteration)
    for (int k = 0; k < count; ++k)
      perStart[static_cast<std::size_t>(k)].onIteration =
          [k, inner = options.onIteration](const solvers::IterationInfo& info) {
            solvers::IterationInfo own = info;
            own.start = k;
            return inner(own);
          };
  auto results = solveTasks(starts, perStart, log, threads, report);
  const int best = bestResult(results, task.spec.verify.tolerance);
  const int chosen = best < 0 ? 0 : best;
  TaskResult out = std::move(results[chosen]);
  out.bestStart = chosen;
  for (int k = 0; k < count; ++k)
    out.starts.push_back(startRecord(starts[k].spec, k, k == chosen ? out : results[k]));
  return out;
}

}  // namespace pemo::tasks
