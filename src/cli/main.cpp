// dogwalk: thin command-line front end over the dogwalk_core library.
#include <cstdio>
#include <exception>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli/cli_output.h"
#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "dogwalk/app/data_dir.h"
#include "dogwalk/common/diagnostic.h"
#include "dogwalk/common/interrupt.h"

namespace dogwalk {

namespace {

int Main(int argc, char** argv) {
  EnsureStandardDescriptors();
  InstallInterruptHandlers();
  CLI::App app{"dogwalk: renders a speed-over-time script as a walking, trotting and galloping "
               "wireframe dog (PNG or EXR frames)",
               "dogwalk"};
  app.set_version_flag("--version", std::string("dogwalk ") + DOGWALK_VERSION);
  app.require_subcommand(1);
  std::string data_dir;
  CLI::Option* data_dir_option = app.add_option("--data-dir", data_dir,
                 "Data folder holding scenes/dogs/default.dog (default: <prefix>/share/dogwalk "
                 "beside the installed binary; also DOGWALK_DATA_DIR)")
      ->type_name("DIR");
  app.footer("Exit codes: 0 ok, 1 usage, 2 bad input, 3 output failure, "
             "130/143 interrupted.\nRun 'dogwalk COMMAND --help' for a command's options.");
  CommandRunner run;
  AddRenderCommand(app, run);
  AddCheckCommand(app, run);
  AddTraceCommand(app, run);
  AddDiagramCommand(app, run);
  AddExportCommand(app, run);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    std::fputs(app.help().c_str(), stdout);
    return kExitOk;
  } catch (const CLI::CallForAllHelp& e) {
    std::fputs(app.help("", CLI::AppFormatMode::All).c_str(), stdout);
    return kExitOk;
  } catch (const CLI::ParseError& e) {
    // --help on a subcommand and --version also arrive here, with code 0.
    return app.exit(e) == 0 ? kExitOk : kExitUsage;
  }
  try {
    if (data_dir_option->count() > 0) SetDataDirOption(data_dir);
    CheckDataDirOverride();
    return run ? run() : kExitUsage;
  } catch (const InputError& e) {
    Say("{}\n", e.what());
    return kExitInput;
  } catch (const OutputError& e) {
    Say("dogwalk: {}\n", e.what());
    return kExitOutput;
  } catch (const Interrupted& e) {
    Say("dogwalk: {}; nothing written\n", e.what());
    return 128 + e.signal();
  }
}

}  // namespace
}  // namespace dogwalk

int main(int argc, char** argv) {
  try {
    return dogwalk::Main(argc, argv);
  } catch (const std::exception& e) {
    dogwalk::Say("dogwalk: internal error: {}\n", e.what());
    return dogwalk::kExitInternal;
  }
}
