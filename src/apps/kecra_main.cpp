// Entry point of the `kecra` command line; all logic lives in the library.
#include "kecra/cli/app.hpp"

int main(int argc, char** argv) { return kecra::cli::RunApp(argc, argv); }
