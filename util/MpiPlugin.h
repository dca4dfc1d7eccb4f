#pragma once
// The C interface of libvolt_mpi.so (util/MpiPlugin.cpp): the MPI calls Volt makes, behind a
// plugin that util/Mpi.cpp loads only when the process was started by mpirun, so that no other
// run of volt loads MPI's libraries. Functions that can fail return 0 on success and otherwise
// write a message into err (at most errSize bytes). Calls may come from any thread; the plugin
// serializes them (MPI_THREAD_SERIALIZED).

#include <cstddef>

extern "C" {

/// MPI_Init_thread; this process's rank and the number of ranks.
int volt_mpi_init(int* rank, int* size, char* err, std::size_t errSize);
void volt_mpi_finalize();

/// A shared counter on rank 0 (an RMA window): collective. next() is its value before adding 1,
/// atomic across ranks and threads; reset() is collective and sets it to 0 once every rank has
/// stopped taking from it.
void* volt_mpi_counter_open();
long long volt_mpi_counter_next(void* counter);
void volt_mpi_counter_reset(void* counter);
void volt_mpi_counter_close(void* counter);

/// Collective: every rank's `count` floats (or doubles) summed into rank 0's (root 0 only) or
/// into every rank's (all != 0), in place.
int volt_mpi_sum_floats(float* data, std::size_t count, int all);
int volt_mpi_sum_doubles(double* data, std::size_t count, int all);

/// Point to point, blocking: `bytes` bytes to or from a rank, with a tag.
int volt_mpi_send(const void* data, std::size_t bytes, int to, int tag);
int volt_mpi_recv(void* data, std::size_t bytes, int from, int tag);
/// Both at once, neither waiting on the other: `outBytes` to rank `to`, `inBytes` from `from`.
int volt_mpi_exchange(const void* out, std::size_t outBytes, int to, void* in, std::size_t inBytes, int from,
                      int tag);

/// Collective: the largest of every rank's value (so: whether any rank has a flag set, or the
/// highest rank that has one).
int volt_mpi_max(int value);
void volt_mpi_barrier();
}
