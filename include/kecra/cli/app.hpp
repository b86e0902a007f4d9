// The `kecra` command line: subcommands that call into the library. main() only calls RunApp.
#pragma once

namespace kecra::cli {

// Exit statuses of every subcommand.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;    // the job ran and failed (e.g. a simulation error)
inline constexpr int kExitBadInput = 2;   // bad option, file or environment: nothing was run

// Parses the arguments, runs the chosen subcommand, prints errors as one line on stderr.
int RunApp(int argc, char** argv);

}  // namespace kecra::cli
