// freemorph: parse the command line, run one command, map its outcome to an exit status.
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <exception>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include "core/error.h"
#include "tools/freemorph/cli.h"
#include "tools/freemorph/commands.h"
#include "tools/io/library_versions.h"

namespace {

using fm::cli::Exit;

// The one flag a signal handler may touch; the render reads it through RenderControl.
std::atomic<bool> cancelRequested{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void OnInterrupt(int) { cancelRequested.store(true); }

// SA_RESETHAND: the first Ctrl-C asks the render to stop cleanly, a second one kills at once.
void CatchInterrupt() {
  struct sigaction action = {};
  action.sa_handler = OnInterrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &action, nullptr);
}

int Code(Exit e) { return static_cast<int>(e); }

int Run(const std::vector<std::string>& args) {
  using namespace fm::cli;
  const Invocation inv = ParseCommandLine(args);
  const RunContext context{cancelRequested, ::isatty(STDERR_FILENO) == 1, std::cout, std::cerr};
  switch (inv.command) {
    case Command::Help:
      std::cout << HelpText(inv.helpTopic);
      return Code(Exit::Ok);
    case Command::Version:
      std::cout << "freemorph " FM_VERSION "\n" << fm::LibraryVersions() << "\n";
      return Code(Exit::Ok);
    case Command::Render:
      CatchInterrupt();
      RunRender(inv.scenePath, inv.render, context);
      return Code(Exit::Ok);
    case Command::Encode:
      CatchInterrupt();
      RunEncode(inv.encode, context);
      return Code(Exit::Ok);
    case Command::Check:
      CatchInterrupt();
      return Code(RunCheck(inv.scenePath, inv.check, context));
    case Command::Sheet:
      CatchInterrupt();
      RunSheet(inv.scenePath, inv.sheet, context);
      return Code(Exit::Ok);
    case Command::Tradeoff:
      CatchInterrupt();
      RunTradeoff(inv.scenePath, inv.tradeoff, context);
      return Code(Exit::Ok);
    case Command::Validate:
      RunValidate(inv.scenePath, std::cout);
      return Code(Exit::Ok);
    case Command::Info:
      RunInfo(inv.scenePath, std::cout);
      return Code(Exit::Ok);
  }
  return Code(Exit::Internal);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Run(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const fm::cli::UsageError& e) {
    std::cerr << "freemorph: " << e.what() << "\n(see freemorph --help)\n";
    return Code(Exit::Usage);
  } catch (const fm::ValueError& e) {
    std::cerr << "freemorph: " << e.what() << "\n";
    return Code(Exit::Usage);
  } catch (const fm::ConfigError& e) {
    if (e.Diagnostics().empty()) std::cerr << e.what() << "\n";
    for (const fm::Diagnostic& d : e.Diagnostics()) std::cerr << d.Format() << "\n";
    return Code(Exit::InvalidScene);
  } catch (const fm::IoError& e) {
    std::cerr << "freemorph: " << e.what() << "\n";
    return Code(Exit::Io);
  } catch (const fm::NoDevice& e) {
    std::cerr << "freemorph: " << e.what() << "\n";
    return Code(Exit::NoDevice);
  } catch (const fm::Cancelled&) {
    std::cerr << "freemorph: cancelled\n";
    return Code(Exit::Cancelled);
  } catch (const std::bad_alloc&) {
    std::cerr << "freemorph: internal error: out of memory\n";
    return Code(Exit::Internal);
  } catch (const std::exception& e) {
    std::cerr << "freemorph: internal error: " << e.what() << "\n";
    return Code(Exit::Internal);
  }
}
