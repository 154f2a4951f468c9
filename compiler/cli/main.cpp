// jcfc: the JCF compiler. Its pipeline reads top to bottom: args -> input (JSON with
// positions) -> validated model -> frame plan -> specialized variants -> bundle.
#include <exception>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include "cli/check_command.h"
#include "cli/cli_args.h"
#include "cli/usage_text.h"
#include "jcf/spirv/versions.hpp"

#ifndef JCF_VERSION
#define JCF_VERSION "0.0.0"
#endif

namespace {

int run(int argc, char** argv) {
  std::vector<std::string> arguments(argv + 1, argv + argc);
  jcf::cli::ArgsResult parsed = jcf::cli::parseArgs(arguments);
  if (!parsed.args) {
    const bool command = !arguments.empty() && jcf::cli::isCommand(arguments[0]);
    std::cerr << "jcfc: " << parsed.error << "\n"
              << "run 'jcfc " << (command ? arguments[0] + " --help" : std::string("--help"))
              << "' for the usage\n";
    return 2;
  }
  switch (parsed.args->command) {
    case jcf::cli::Command::Help:
      std::cout << jcf::cli::usageText(parsed.args->helpFor);
      return 0;
    case jcf::cli::Command::Version:
      std::cout << "jcfc " << JCF_VERSION << " (" << jcf::spirv::libraryVersions() << ")\n";
      return 0;
    case jcf::cli::Command::Check:
      return jcf::cli::runCheck(parsed.args->check, std::cin, std::cout, std::cerr);
    case jcf::cli::Command::Compile:
      return jcf::cli::runCompile(parsed.args->compile, std::cout, std::cerr);
    case jcf::cli::Command::Inspect:
      return jcf::cli::runInspect(parsed.args->inspect, std::cout, std::cerr);
    case jcf::cli::Command::Serve:
      return jcf::serve::runServe(parsed.args->serve, std::cout, std::cerr);
  }
  return 2;
}

}  // namespace

// The last resort, not the error handling: every stage reports its errors as values; this only
// turns what would be an abort (an exhausted memory cap, a library's exception) into a message.
int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::bad_alloc&) {
    std::cerr << "jcfc: out of memory\n";
  } catch (const std::exception& e) {
    std::cerr << "jcfc: internal error: " << e.what() << " (please report it with the input)\n";
  }
  return 1;
}
