#include "util/Mpi.h"

#include "util/MpiPlugin.h"
#include "util/Plugin.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <new>

#include <unistd.h>

namespace volt {

namespace {

struct Plugin {
    decltype(&volt_mpi_init) init;
    decltype(&volt_mpi_finalize) finalize;
    decltype(&volt_mpi_counter_open) counterOpen;
    decltype(&volt_mpi_counter_next) counterNext;
    decltype(&volt_mpi_counter_reset) counterReset;
    decltype(&volt_mpi_counter_close) counterClose;
    decltype(&volt_mpi_sum_floats) sumFloats;
    decltype(&volt_mpi_sum_doubles) sumDoubles;
    decltype(&volt_mpi_send) send;
    decltype(&volt_mpi_recv) recv;
    decltype(&volt_mpi_exchange) exchange;
    decltype(&volt_mpi_max) max;
};

const Plugin& plugin() {
    static const Plugin p = [] {
        const char* file = "libvolt_mpi.so";
        void* lib = nullptr;
        try {
            lib = loadPlugin(file, "MPI");
        } catch (const std::runtime_error& e) {
            throw std::runtime_error(std::string("started by mpirun, but ") + e.what() +
                                     " (Volt is built with MPI where libopenmpi-dev is installed)");
        }
        auto get = [&](auto& f, const char* name) { pluginFunction(f, lib, file, name); };
        Plugin q;
        get(q.init, "volt_mpi_init"), get(q.finalize, "volt_mpi_finalize");
        get(q.counterOpen, "volt_mpi_counter_open"), get(q.counterNext, "volt_mpi_counter_next");
        get(q.counterReset, "volt_mpi_counter_reset"), get(q.counterClose, "volt_mpi_counter_close");
        get(q.sumFloats, "volt_mpi_sum_floats"), get(q.sumDoubles, "volt_mpi_sum_doubles");
        get(q.send, "volt_mpi_send"), get(q.recv, "volt_mpi_recv"), get(q.max, "volt_mpi_max");
        get(q.exchange, "volt_mpi_exchange");
        return q;
    }();
    return p;
}

const char* firstOf(std::initializer_list<const char*> names) {
    for (const char* n : names)
        if (const char* v = std::getenv(n); v && *v) return v;
    return nullptr;
}

void check(int rc, const char* what) {
    if (rc != 0) throw std::runtime_error(std::string("MPI: ") + what + " failed");
}

}  // namespace

bool startedByMpi() { return firstOf({"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"}) != nullptr; }

int rankFromEnvironment() {
    const char* r = firstOf({"OMPI_COMM_WORLD_RANK", "PMI_RANK", "PMIX_RANK", "SLURM_PROCID"});
    return r ? std::atoi(r) : 0;
}

int sizeFromEnvironment() {
    const char* n = firstOf({"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "SLURM_NTASKS"});
    return n ? std::max(1, std::atoi(n)) : 1;
}

bool launcherOnTerminal() {
    std::error_code ec;
    const std::string err =
        std::filesystem::read_symlink("/proc/" + std::to_string(::getppid()) + "/fd/2", ec).string();
    return !ec && (err.rfind("/dev/pts/", 0) == 0 || err.rfind("/dev/tty", 0) == 0);
}

Mpi::Mpi() {
    char err[256] = "";
    if (plugin().init(&rank_, &size_, err, sizeof err) != 0) throw std::runtime_error(std::string("MPI: ") + err);
}

namespace {
Mpi* started = nullptr;
}

Mpi& Mpi::world() {
    static Mpi mpi;
    started = &mpi;
    return mpi;
}

void Mpi::finishIfStarted() {
    if (started) started->finish();
}

void Mpi::agree(const std::function<void()>& step) {
    std::string error;
    bool elsewhere = false;
    try {
        step();
    } catch (const ErrorElsewhere&) {
        elsewhere = true;
    } catch (const std::bad_alloc&) {
        error = "out of memory: the job needs more than this machine could give it";
    } catch (const std::exception& e) {
        error = *e.what() ? e.what() : "an error";
    }
    // The lowest failing rank has the highest value.
    const int failed = max(error.empty() && !elsewhere ? 0 : size_ - rank_);
    if (failed == 0) return;
    const int who = size_ - failed;
    if (who == rank_ && rank_ != 0) {
        const std::uint64_t length = error.size();
        send(&length, sizeof length, 0, 1);
        send(error.data(), error.size(), 0, 2);
    }
    if (rank_ != 0) throw ErrorElsewhere();
    if (who != 0) {
        std::uint64_t length = 0;
        receive(&length, sizeof length, who, 1);
        error.assign(std::size_t(std::min<std::uint64_t>(length, 1 << 20)), '\0');
        receive(error.data(), error.size(), who, 2);
        error += " (rank " + std::to_string(who) + ")";
    }
    throw std::runtime_error(error);
}

Mpi::Counter::Counter(Mpi&) : counter_(plugin().counterOpen()) {}
Mpi::Counter::~Counter() { plugin().counterClose(counter_); }
long long Mpi::Counter::next() { return plugin().counterNext(counter_); }
void Mpi::Counter::reset() { plugin().counterReset(counter_); }

void Mpi::sumToRoot(float* data, std::size_t count) { check(plugin().sumFloats(data, count, 0), "a sum"); }
void Mpi::sumToAll(float* data, std::size_t count) { check(plugin().sumFloats(data, count, 1), "a sum"); }
void Mpi::sumToAll(double* data, std::size_t count) { check(plugin().sumDoubles(data, count, 1), "a sum"); }
void Mpi::send(const void* data, std::size_t bytes, int to, int tag) {
    check(plugin().send(data, bytes, to, tag), "a send");
}
void Mpi::receive(void* data, std::size_t bytes, int from, int tag) {
    check(plugin().recv(data, bytes, from, tag), "a receive");
}
void Mpi::exchange(const void* out, std::size_t outBytes, int to, void* in, std::size_t inBytes, int from, int tag) {
    check(plugin().exchange(out, outBytes, to, in, inBytes, from, tag), "an exchange");
}
int Mpi::max(int value) { return plugin().max(value); }

void Mpi::finish() {
    if (finished_) return;
    finished_ = true;
    plugin().finalize();
}

}  // namespace volt
