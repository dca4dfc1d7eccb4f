// The `volt` command line: parse arguments, call one library function, report.
#include "tools/Commands.h"
#include "util/HugePages.h"

int main(int argc, char** argv) {
    volt::heapOnHugePages();
    return volt::tools::run(argc, argv);
}
