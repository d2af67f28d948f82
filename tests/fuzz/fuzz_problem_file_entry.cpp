#include <string>

#include "fuzz_entry.hpp"
#include "pemo/core/error.hpp"
#include "pemo/tasks/problem_file.hpp"

namespace pemo::fuzz {

Outcome fuzzProblemFileOnce(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    tasks::parseProblemText(text, PEMO_FUZZ_PROBLEM_PATH);
  } catch (const Error&) {
    return Outcome::Rejected;
  }
  return Outcome::Accepted;
}

}  // namespace pemo::fuzz
