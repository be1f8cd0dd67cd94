#include "ccpilot/app/cli.hpp"

int main(int argc, char** argv) { return ccpilot::app::runCli(argc, argv); }
