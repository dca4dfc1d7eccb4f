#include "tools/Commands.h"

#include "tools/Command.h"
#include "tools/Documents.h"
#include "util/CpuPath.h"
#include "util/InputChecks.h"
#include "util/Mpi.h"
#include "util/Suggest.h"
#include "volt/Version.h"

#include <tbb/global_control.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <optional>

namespace volt::tools {

// Each subcommand's declaration, in its file under tools/commands/.
Command voxelizeCommand();
Command csgCommand();
Command textureCommand();
Command importCommand();
Command renderCommand();
Command infoCommand();
Command meshCommand();
Command serveCommand();

const std::vector<Command>& commands() {
    static const std::vector<Command> table{
        voxelizeCommand(),  // commands/Voxelize.cpp
        csgCommand(),       // commands/Csg.cpp
        textureCommand(),   // commands/Texture.cpp
        importCommand(),    // commands/Import.cpp
        renderCommand(),    // commands/Render.cpp
        infoCommand(),      // commands/Info.cpp
        meshCommand(),      // commands/Mesh.cpp
        serveCommand(),     // commands/Serve.cpp
    };
    return table;
}

namespace {

// "volt NAME ..." and its continued lines, indented under the first.
std::string synopsisOf(const Command& c) {
    const std::string head = std::string("volt ") + c.name + " ";
    std::string out;
    for (std::size_t i = 0; i < c.synopsis.size(); ++i)
        out += (i ? std::string(head.size(), ' ') : head) + c.synopsis[i] + "\n";
    return out;
}

// The help's footer: the synopsis, then the examples.
std::string footerOf(const Command& c) {
    std::string out = synopsisOf(c);
    if (!c.examples.empty()) out += "\nExamples:\n";
    for (const char* e : c.examples) out += std::string("  ") + e + "\n";
    return out;
}

// Each option's value as the synopsis writes it ("--samples N", "-o IMAGE.png"), not CLI11's
// types ("INT:INT in [1 - 4096]"); a required one says so in words.
void nameValuesAsTheSynopsis(CLI::App& sub, const Command& c) {
    std::string synopsis;
    for (const char* line : c.synopsis) synopsis += std::string(" ") + line + " ";
    // The word after " --name " or "[--name " (or -n), up to a space, ']' or '|'.
    auto valueAfter = [&](const std::string& flag) {
        for (const char* before : {" ", "["}) {
            const std::size_t at = synopsis.find(before + flag + " ");
            if (at == std::string::npos) continue;
            const std::size_t from = at + 1 + flag.size() + 1, to = synopsis.find_first_of(" ]|", from);
            return synopsis.substr(from, to - from);
        }
        return std::string();
    };
    for (CLI::Option* o : sub.get_options()) {
        std::string excludes;
        for (const CLI::Option* other : o->get_excludes()) excludes += (excludes.empty() ? "" : ", ") + other->get_name();
        if (!excludes.empty()) excludes = "(not with " + excludes + ")";
        if (o->get_items_expected_max() == 0) {  // a flag takes no value
            if (!excludes.empty()) o->option_text(excludes);
            continue;
        }
        std::string value;
        if (!o->get_positional()) {
            for (const std::string& flag : o->get_lnames())
                if (value.empty()) value = valueAfter("--" + flag);
            for (const std::string& flag : o->get_snames())
                if (value.empty()) value = valueAfter("-" + flag);
            if (value.empty()) value = "VALUE";
        }
        if (o->get_required()) value += value.empty() ? "(required)" : " (required)";
        if (!excludes.empty()) value += (value.empty() ? "" : " ") + excludes;
        if (!value.empty()) o->option_text(value);
    }
}

}  // namespace

std::string synopses() {
    std::string out;
    for (const Command& c : commands()) out += synopsisOf(c);
    return out + "volt SUBCOMMAND ... [--threads N]\n"
                 "volt --help | volt help SUBCOMMAND | volt SUBCOMMAND --help | volt --version\n"
                 "volt --man | volt --bash-completion\n";
}

namespace {

// A usage error, with the closest subcommand or option as a hint.
int usageError(const CLI::App& app, const CLI::ParseError& e, int argc, char** argv) {
    std::string message = e.what();
    const CLI::App* where = &app;
    for (const CLI::App* sub : app.get_subcommands()) where = sub;
    std::vector<std::string> names;
    for (const CLI::Option* o : where->get_options())
        for (const std::string& n : o->get_lnames()) names.push_back("--" + n);
    // CLI11 says "The following arguments were not expected: x.toml --x" for an unknown flag,
    // naming too the words it took as the flag's values: the flag alone is the mistake.
    for (int i = 1; i < argc && message.find("not expected") != std::string::npos; ++i) {
        const std::string arg = argv[i], flag = arg.substr(0, arg.find('='));
        if (arg.rfind("--", 0) == 0 && message.find(arg) != std::string::npos &&
            std::find(names.begin(), names.end(), flag) == names.end()) {
            message = "unknown option '" + flag + "'" + didYouMean(flag, names);
            break;
        }
    }
    const std::string help = where == &app ? "volt --help" : "volt " + where->get_name() + " --help";
    std::fprintf(stderr, "volt: %s; see '%s'\n", message.c_str(), help.c_str());
    return 2;
}

}  // namespace

namespace {

// The command line, parsed and run (run() below joins an MPI job around it).
int runCommand(int argc, char** argv) {
    // A VOLT_CPU that names no path this CPU runs is refused before any work.
    CpuPath path;
    try {
        path = cpuPath();
    } catch (const std::exception& e) {
        std::fprintf(stderr, "volt: %s\n", e.what());
        return 2;
    }
    CLI::App app{"Volt: volume graphics and volumetric ray tracing", "volt"};
    app.set_version_flag("--version", std::string("volt ") + kVersion + " (vector path " + cpuPathName(path) +
                                          (std::getenv("VOLT_CPU") && *std::getenv("VOLT_CPU") ? ", from VOLT_CPU)" : ")"));
    app.require_subcommand(1);
    app.fallthrough(false);
    app.footer(synopses());
    std::vector<std::pair<CLI::App*, std::function<int()>>> runners;
    int threads = 0;
    for (const Command& c : commands()) {
        CLI::App* sub = app.add_subcommand(c.name, c.summary);
        sub->footer(footerOf(c));
        runners.emplace_back(sub, c.declare(*sub));
        sub->add_option("--threads", threads, "threads this process uses (default: every core; under mpirun, each rank's)")
            ->check(wholeNumberIn(1, 4096));
        nameValuesAsTheSynopsis(*sub, c);
        sub->get_option("--threads")->option_text("N");
    }
    // `volt help` and `volt help CMD`: the same as --help.
    std::vector<char*> args(argv, argv + argc);
    static char helpFlag[] = "--help";
    if (argc > 1 && std::string(argv[1]) == "help") {
        args.erase(args.begin() + 1);
        args.push_back(helpFlag);
        argc = static_cast<int>(args.size());
        argv = args.data();
    }
    // The manual page and the bash completion, from the commands just declared.
    if (argc == 2 && (std::string(argv[1]) == "--man" || std::string(argv[1]) == "--bash-completion")) {
        std::fputs((std::string(argv[1]) == "--man" ? manPage(app) : bashCompletion(app)).c_str(), stdout);
        return 0;
    }
    // An unknown first word is a misspelled subcommand, not a positional argument.
    if (argc > 1 && argv[1][0] != '-') {
        std::vector<std::string> names;
        for (const CLI::App* sub : app.get_subcommands({})) names.push_back(sub->get_name());
        if (std::find(names.begin(), names.end(), argv[1]) == names.end()) {
            std::fprintf(stderr, "volt: unknown command '%s'%s; see 'volt --help'\n", argv[1],
                         didYouMean(argv[1], names).c_str());
            return 2;
        }
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
        return usageError(app, e, argc, argv);
    }

    std::optional<tbb::global_control> limit;
    if (threads > 0) limit.emplace(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
    try {
        for (const auto& [sub, runner] : runners) {
            if (!sub->parsed()) continue;
            // Each rank would write the same output: only a render is shared out.
            if (sizeFromEnvironment() > 1 && sub->get_name() != "render") {
                std::fprintf(stderr, "volt %s: under mpirun only `volt render` runs across ranks; run it once\n",
                             sub->get_name().c_str());
                return 2;
            }
            return runner();
        }
    } catch (const CLI::ParseError& e) {  // an option's value found wrong once it is used
        return usageError(app, e, argc, argv);
    } catch (const ErrorElsewhere&) {
        return 1;
    } catch (const std::bad_alloc&) {
        std::fprintf(stderr, "volt: out of memory: the job needs more than this machine could give it\n");
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "volt: %s\n", oneLine(e.what()).c_str());
        return 1;
    }
    return 0;
}

}  // namespace

int run(int argc, char** argv) {
    // Under mpirun every rank joins the job first, so that what rank 0 says is said before
    // MPI_Finalize, which every rank waits in (mpirun ends the job at a rank's failing exit).
    // Every rank meets the same errors, or agrees on one (util/Mpi.h): rank 0 alone says it.
    if (startedByMpi()) {
        const bool root = rankFromEnvironment() == 0;
        if (!root) std::freopen("/dev/null", "w", stderr);
        try {
            Mpi::world();
        } catch (const std::exception& e) {
            std::fprintf(stderr, "volt: %s\n", oneLine(e.what()).c_str());
            return 1;
        }
    }
    const int code = runCommand(argc, argv);
    Mpi::finishIfStarted();
    return code;
}

}  // namespace volt::tools
