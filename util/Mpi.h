#pragma once
// Volt under mpirun: the ranks of one job, through libvolt_mpi.so (util/MpiPlugin.h), which is
// loaded only when the environment says that mpirun started the process, so that no other run
// of volt loads MPI's libraries. Built when Debian's libopenmpi-dev (or another MPI) is present.
//
//   if (volt::startedByMpi()) {
//       volt::Mpi& mpi = volt::Mpi::world();            // MPI_Init_thread on first use
//       mpi.agree([&] { scene = open(path); });         // every rank, or one error for all
//       volt::Mpi::Counter tiles(mpi);                   // a counter on rank 0
//       ... long long t = tiles.next(); ...
//       mpi.finish();                                    // MPI_Finalize, before the process ends
//   }

#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>

namespace volt {

/// Whether mpirun (Open MPI), mpiexec (MPICH) or srun (Slurm's PMI) started this process.
bool startedByMpi();
/// This process's rank as its launcher's environment gives it, before MPI is initialized (0
/// when not started by one): which rank prints what every rank would.
int rankFromEnvironment();
/// The number of ranks the launcher's environment gives (1 when not started by one).
int sizeFromEnvironment();
/// Whether the launcher that started this process on this machine (its parent, mpirun) writes
/// its stderr to a terminal: mpirun passes the ranks' output on through pipes, so that a rank's
/// own stderr never is one, and rank 0 draws progress when mpirun's is.
bool launcherOnTerminal();

/// An error another rank met: this rank stops as well, and says nothing (rank 0 says it).
struct ErrorElsewhere : std::runtime_error {
    ErrorElsewhere() : std::runtime_error("an error on another rank") {}
};

class Mpi {
public:
    /// The job's ranks, initialized on first use. Throws std::runtime_error when Volt was built
    /// without MPI (the plugin is missing) or MPI cannot start.
    static Mpi& world();

    int rank() const { return rank_; }
    int size() const { return size_; }

    /// Runs `step` on every rank, then agrees: when it threw on any rank, every rank throws -
    /// rank 0 the error of the lowest rank that failed (naming that rank when it is not 0), the
    /// others ErrorElsewhere. Collective.
    void agree(const std::function<void()>& step);

    /// A counter on rank 0 that every rank's threads take numbers from (tiles, frames).
    class Counter {
    public:
        explicit Counter(Mpi& mpi);  ///< collective
        ~Counter();
        Counter(const Counter&) = delete;
        Counter& operator=(const Counter&) = delete;
        long long next();  ///< its value before adding 1, atomic across ranks and threads
        void reset();      ///< collective: back to 0 once every rank has stopped taking
    private:
        void* counter_;
    };

    /// Collective sums, in place: into rank 0's buffer, or into every rank's.
    void sumToRoot(float* data, std::size_t count);
    void sumToAll(float* data, std::size_t count);
    void sumToAll(double* data, std::size_t count);
    void send(const void* data, std::size_t bytes, int to, int tag);
    void receive(void* data, std::size_t bytes, int from, int tag);
    /// Sends `outBytes` to rank `to` while receiving `inBytes` from rank `from` (a ring's step:
    /// every rank sending and receiving at once does not deadlock).
    void exchange(const void* out, std::size_t outBytes, int to, void* in, std::size_t inBytes, int from, int tag);
    int max(int value);  ///< collective

    /// MPI_Finalize; the process must end soon after (Open MPI's mpirun fails a job whose rank
    /// exits without it).
    void finish();
    /// finish() if world() was ever called.
    static void finishIfStarted();

private:
    Mpi();
    int rank_ = 0, size_ = 1;
    bool finished_ = false;
};

}  // namespace volt
