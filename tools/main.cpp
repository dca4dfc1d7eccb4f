// The `volt` command line: parse arguments, call one library function, report.
#include "tools/Commands.h"

int main(int argc, char** argv) { return volt::tools::run(argc, argv); }
