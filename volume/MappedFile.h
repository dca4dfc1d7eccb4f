#pragma once
// A file mapped read-only into memory, whole. OpenVDB's own file reader seeks and reads in small
// pieces, a system call each; reading through a mapping took the knot level set of the benchmark
// in a third of the time.
//
//   volt::MappedFile file("in.vdb", /*populate=*/true);  // throws VolumeError "in.vdb: ..."
//   use(file.data(), file.size());
//
// populate maps every page at once (one system call, for a file about to be read through);
// otherwise pages come in as they are first read. The file stays open (fd()) for reading it
// without the mapping.

#include "volume/Volume.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstddef>
#include <filesystem>

namespace volt {

class MappedFile {
public:
    MappedFile(const std::filesystem::path& path, bool populate) {
        fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
        if (fd_ < 0) throw VolumeError(path.string() + ": cannot be opened");
        struct stat status {};
        if (::fstat(fd_, &status) == 0 && status.st_size > 0) {
            size_ = static_cast<std::size_t>(status.st_size);
            void* p = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE | (populate ? MAP_POPULATE : 0), fd_, 0);
            data_ = p == MAP_FAILED ? nullptr : static_cast<char*>(p);
        }
        if (!data_) {
            ::close(fd_);
            throw VolumeError(path.string() + ": cannot be read");
        }
    }
    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;
    ~MappedFile() {
        ::munmap(data_, size_);
        ::close(fd_);
    }

    char* data() const { return data_; }
    std::size_t size() const { return size_; }
    int fd() const { return fd_; }

private:
    int fd_ = -1;
    char* data_ = nullptr;
    std::size_t size_ = 0;
};

}  // namespace volt
