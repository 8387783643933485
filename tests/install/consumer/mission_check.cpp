// Consumer of an installed DTES through dtes::cli (the library the dtes command is): `dtes validate` on the mission
// given, in process. Exit 0 when it validates and says so, 1 otherwise.
#include <cstdio>
#include <sstream>

#include "dtes/cli/app.hpp"

int main(int argc, char** argv) {
  if (argc != 2) return 1;
  std::ostringstream out, err;
  const int code = dtes::cli::run_app({"validate", argv[1]}, out, err);
  std::printf("%s%s", out.str().c_str(), err.str().c_str());
  return code == 0 && !out.str().empty() ? 0 : 1;
}
