#pragma once
/// @file fuzz_entry.hpp
/// One entry point per fuzz target, shared by the libFuzzer executables (PEMO_FUZZ=ON) and the
/// regression test that replays tests/fuzz/regressions/<target>/ in every normal build, so a
/// fixed finding is checked by exactly the code that found it.
///
/// Contract of every entry point: a pemo::Error from the code under test is an accepted way to
/// reject the input and is swallowed; anything else (another exception type, a crash, a
/// sanitizer report, a hang) escapes and is a finding.

#include <cstddef>
#include <cstdint>

namespace pemo::fuzz {

/// What the code under test made of one input (for tests: seeds must be accepted, or the
/// harness never reaches the code behind the parser).
enum class Outcome { Accepted, Rejected };

/// Feeds the bytes as URDF text to multibody::loadUrdfString(); on success builds the Data of
/// the model and runs computeInverseDynamics() once at a fixed state. A pemo::Error after a
/// successful load is not swallowed: the loader promised a model the algorithms accept.
Outcome fuzzUrdfOnce(const std::uint8_t* data, std::size_t size);

/// Feeds the bytes as a problem file to tasks::parseProblemText(), named as a file in
/// examples/humanoid_arm/ so that `urdf: humanoid_arm.urdf` resolves.
Outcome fuzzProblemFileOnce(const std::uint8_t* data, std::size_t size);

}  // namespace pemo::fuzz
