#pragma once
// Running volt under mpirun from a test (tests/tools/Mpi*Test.cpp): whether this build can, and
// the run itself, oversubscribed on this machine's cores as Open MPI needs for more ranks than
// cores.

#include "support/RunVolt.h"

#include <filesystem>
#include <string>

namespace volt::test {

inline bool haveMpi() {
    return shell("command -v mpirun").code == 0 &&
           std::filesystem::exists(std::filesystem::path(VOLT_BINARY).parent_path() / "libvolt_mpi.so");
}

// mpirun as root needs Open MPI's consent; --quiet keeps its own report of a failed rank off.
// Under the sanitizers the ranks leave leak checking off: Open MPI unloads its components at
// MPI_Finalize, so LeakSanitizer reports what they kept with frames it cannot name (and cannot
// be told to pass over); the code the ranks run is leak-checked in the one-process tests.
inline Result mpirun(const std::string& ranksAndArgs) {
    return shell("ASAN_OPTIONS=\"$ASAN_OPTIONS:detect_leaks=0\" OMPI_ALLOW_RUN_AS_ROOT=1 "
                 "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --quiet --oversubscribe " +
                 ranksAndArgs);
}

}  // namespace volt::test
