#include "io/cli.h"

#include <omp.h>

#include <iostream>

#include "io/version.h"

namespace braid {

Cli::Cli(std::string name, const std::string& description, const std::string& examples)
    : app(description, name), name_(std::move(name)) {
  app.footer("Examples:\n" + examples +
             "\nExit codes: 0 success, 1 runtime or I/O error, 2 usage or input error, "
             "3 numerical instability.");
  app.set_version_flag("--version", name_ + " (braidsim) " BRAID_VERSION " commit " BRAID_GIT_COMMIT);
  app.add_flag("-q,--quiet", quiet, "Print only warnings and errors");
}

void Cli::add_io(const std::string& input_help, const std::string& output_help, bool optional) {
  auto* in = app.add_option("inputs", inputs, input_help);
  if (!optional) in->required();
  app.add_option("-o,--output", output, output_help)->required();
}

void Cli::add_threads() {
  has_threads_ = true;
  app.add_option("--threads", threads, "Number of threads (0 = all cores)")
      ->check(CLI::NonNegativeNumber);
}

int Cli::run(int argc, char** argv, const std::function<int()>& body) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << name_ << ": usage error: " << e.what() << "\n(run " << name_ << " --help)\n";
    return kExitInput;
  }
  if (has_threads_ && threads > 0) omp_set_num_threads(threads);
  try {
    return body();
  } catch (const InputError& e) {
    std::cerr << name_ << ": input error: " << e.what() << "\n";
    return kExitInput;
  } catch (const InstabilityError& e) {
    std::cerr << name_ << ": numerical instability: " << e.what() << "\n";
    return kExitInstability;
  } catch (const std::exception& e) {
    std::cerr << name_ << ": error: " << e.what() << "\n";
    return kExitRuntime;
  }
}

}  // namespace braid
