// Uses the installed headers and libraries; prints "consumer ok" when everything it tried works.
#include <iostream>

#include <pemo/core/error.hpp>
#include <pemo/core/exit_status.hpp>
#include <pemo/core/version.hpp>

int main() {
  const pemo::InputError error("consumer: test");
  if (pemo::exitStatusFor(error) != pemo::ExitStatus::InvalidInput) return 1;
  std::cout << "pemo " << PEMO_VERSION_STRING << "\nconsumer ok\n";
  return 0;
}
