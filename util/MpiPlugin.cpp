// libvolt_mpi.so: the MPI calls of util/MpiPlugin.h over Open MPI (or any MPI-3 library). Threads
// share the process's calls through one mutex (MPI_THREAD_SERIALIZED): a render's workers take
// tiles from the shared counter between their tiles, a few times a second each.
#include "util/MpiPlugin.h"

#include <mpi.h>

#include <algorithm>
#include <climits>
#include <cstring>
#include <mutex>
#include <string>
#include <vector>

namespace {

std::mutex calls;

int failWith(const std::string& message, char* err, std::size_t errSize) {
    if (errSize > 0) {
        std::strncpy(err, message.c_str(), errSize - 1);
        err[errSize - 1] = '\0';
    }
    return 1;
}

struct Counter {
    MPI_Win window = MPI_WIN_NULL;
    long long* value = nullptr;  ///< on rank 0 only
};

// MPI counts are ints: a large buffer goes in pieces.
template <typename T>
int sumInPieces(T* data, std::size_t count, bool all, MPI_Datatype type) {
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    const std::size_t piece = std::size_t(1) << 28;
    for (std::size_t at = 0; at < count; at += piece) {
        const int n = int(std::min(piece, count - at));
        const int rc = all ? MPI_Allreduce(MPI_IN_PLACE, data + at, n, type, MPI_SUM, MPI_COMM_WORLD)
                           : MPI_Reduce(rank == 0 ? MPI_IN_PLACE : data + at, data + at, n, type, MPI_SUM, 0,
                                        MPI_COMM_WORLD);
        if (rc != MPI_SUCCESS) return 1;
    }
    return 0;
}

}  // namespace

extern "C" int volt_mpi_init(int* rank, int* size, char* err, std::size_t errSize) {
    int provided = MPI_THREAD_SINGLE;
    if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided) != MPI_SUCCESS)
        return failWith("MPI_Init_thread failed", err, errSize);
    if (provided < MPI_THREAD_SERIALIZED)
        return failWith("the MPI library does not let threads take turns (MPI_THREAD_SERIALIZED)", err, errSize);
    MPI_Comm_rank(MPI_COMM_WORLD, rank);
    MPI_Comm_size(MPI_COMM_WORLD, size);
    return 0;
}

extern "C" void volt_mpi_finalize() { MPI_Finalize(); }

extern "C" void* volt_mpi_counter_open() {
    const std::lock_guard<std::mutex> lock(calls);
    auto* c = new Counter;
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Win_allocate(rank == 0 ? MPI_Aint(sizeof(long long)) : 0, sizeof(long long), MPI_INFO_NULL, MPI_COMM_WORLD,
                     &c->value, &c->window);
    if (rank == 0) *c->value = 0;
    MPI_Barrier(MPI_COMM_WORLD);
    return c;
}

extern "C" long long volt_mpi_counter_next(void* counter) {
    const std::lock_guard<std::mutex> lock(calls);
    auto* c = static_cast<Counter*>(counter);
    const long long one = 1;
    long long before = 0;
    MPI_Win_lock(MPI_LOCK_SHARED, 0, 0, c->window);
    MPI_Fetch_and_op(&one, &before, MPI_LONG_LONG, 0, 0, MPI_SUM, c->window);
    MPI_Win_unlock(0, c->window);
    return before;
}

extern "C" void volt_mpi_counter_reset(void* counter) {
    const std::lock_guard<std::mutex> lock(calls);
    auto* c = static_cast<Counter*>(counter);
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Barrier(MPI_COMM_WORLD);  // every rank done with the pass
    if (rank == 0) {
        MPI_Win_lock(MPI_LOCK_EXCLUSIVE, 0, 0, c->window);
        *c->value = 0;
        MPI_Win_unlock(0, c->window);
    }
    MPI_Barrier(MPI_COMM_WORLD);
}

extern "C" void volt_mpi_counter_close(void* counter) {
    const std::lock_guard<std::mutex> lock(calls);
    auto* c = static_cast<Counter*>(counter);
    MPI_Win_free(&c->window);
    delete c;
}

extern "C" int volt_mpi_sum_floats(float* data, std::size_t count, int all) {
    const std::lock_guard<std::mutex> lock(calls);
    return sumInPieces(data, count, all != 0, MPI_FLOAT);
}

extern "C" int volt_mpi_sum_doubles(double* data, std::size_t count, int all) {
    const std::lock_guard<std::mutex> lock(calls);
    return sumInPieces(data, count, all != 0, MPI_DOUBLE);
}

extern "C" int volt_mpi_send(const void* data, std::size_t bytes, int to, int tag) {
    const std::lock_guard<std::mutex> lock(calls);
    const auto* p = static_cast<const char*>(data);
    std::size_t at = 0;
    do {  // in pieces of at most INT_MAX bytes; one empty message for none
        const int n = int(std::min<std::size_t>(bytes - at, INT_MAX));
        if (MPI_Send(p + at, n, MPI_BYTE, to, tag, MPI_COMM_WORLD) != MPI_SUCCESS) return 1;
        at += std::size_t(n);
    } while (at < bytes);
    return 0;
}

extern "C" int volt_mpi_recv(void* data, std::size_t bytes, int from, int tag) {
    const std::lock_guard<std::mutex> lock(calls);
    auto* p = static_cast<char*>(data);
    std::size_t at = 0;
    do {
        const int n = int(std::min<std::size_t>(bytes - at, INT_MAX));
        if (MPI_Recv(p + at, n, MPI_BYTE, from, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE) != MPI_SUCCESS) return 1;
        at += std::size_t(n);
    } while (at < bytes);
    return 0;
}

extern "C" int volt_mpi_exchange(const void* out, std::size_t outBytes, int to, void* in, std::size_t inBytes,
                                 int from, int tag) {
    const std::lock_guard<std::mutex> lock(calls);
    std::vector<MPI_Request> requests;
    auto pieces = [&](std::size_t bytes, auto post) {
        std::size_t at = 0;
        do {  // as volt_mpi_send: pieces of at most INT_MAX bytes, one empty message for none
            const int n = int(std::min<std::size_t>(bytes - at, INT_MAX));
            requests.emplace_back();
            if (post(at, n, &requests.back()) != MPI_SUCCESS) return false;
            at += std::size_t(n);
        } while (at < bytes);
        return true;
    };
    const bool posted =
        pieces(inBytes,
               [&](std::size_t at, int n, MPI_Request* r) {
                   return MPI_Irecv(static_cast<char*>(in) + at, n, MPI_BYTE, from, tag, MPI_COMM_WORLD, r);
               }) &&
        pieces(outBytes, [&](std::size_t at, int n, MPI_Request* r) {
            return MPI_Isend(static_cast<const char*>(out) + at, n, MPI_BYTE, to, tag, MPI_COMM_WORLD, r);
        });
    if (!posted) return 1;
    return MPI_Waitall(int(requests.size()), requests.data(), MPI_STATUSES_IGNORE) == MPI_SUCCESS ? 0 : 1;
}

extern "C" int volt_mpi_max(int value) {
    const std::lock_guard<std::mutex> lock(calls);
    int out = value;
    MPI_Allreduce(&value, &out, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    return out;
}

extern "C" void volt_mpi_barrier() {
    const std::lock_guard<std::mutex> lock(calls);
    MPI_Barrier(MPI_COMM_WORLD);
}
