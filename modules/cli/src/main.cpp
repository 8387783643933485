#include <iostream>
#include <string>
#include <vector>

#include "dtes/cli/app.hpp"

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  return dtes::cli::run_app(args, std::cout, std::cerr);
}
