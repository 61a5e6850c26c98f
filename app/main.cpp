// The blunt command line; everything lives in the app library so that tests can call it.
#include "app/cli.hpp"

int main(int argc, char** argv) {
  return blunt::run_cli(argc, argv);
}
