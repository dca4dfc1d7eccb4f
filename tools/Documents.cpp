#include "tools/Documents.h"

#include "tools/Command.h"
#include "volt/Version.h"

#include <sstream>

namespace volt::tools {

namespace {

// Text as roff reads it: backslashes and hyphens escaped, no line starting with a control dot.
std::string roff(const std::string& text) {
    std::string out;
    for (const char c : text) {
        if (c == '\\') out += "\\e";
        else if (c == '-') out += "\\-";
        else out += c;
    }
    if (!out.empty() && (out[0] == '.' || out[0] == '\'')) out = "\\&" + out;
    return out;
}

const CLI::App* subcommand(const CLI::App& app, const char* name) {
    for (const CLI::App* sub : app.get_subcommands({}))
        if (sub->get_name() == name) return sub;
    return nullptr;
}

}  // namespace

std::string manPage(const CLI::App& app) {
    std::ostringstream m;
    m << ".TH VOLT 1 \"\" \"volt " << kVersion << "\" \"Volt\"\n";
    m << ".SH NAME\nvolt \\- volume graphics and volumetric ray tracing\n";
    m << ".SH SYNOPSIS\n.nf\n";
    for (const Command& c : commands()) {
        const std::string head = std::string("volt ") + c.name + " ";
        for (std::size_t i = 0; i < c.synopsis.size(); ++i)
            m << roff((i ? std::string(head.size(), ' ') : head) + c.synopsis[i]) << "\n";
    }
    m << roff("volt --help | volt help COMMAND | volt --version | volt --man | volt --bash-completion") << "\n.fi\n";
    m << ".SH DESCRIPTION\nVolt makes volumes from meshes, CSG models and scans, bakes solid textures into "
         "them, and ray traces them with geometric objects: isosurfaces, projections and composites, with "
         "shadows, reflections and transparency.\n";
    m << ".SH COMMANDS\n";
    for (const Command& c : commands()) {
        const CLI::App* sub = subcommand(app, c.name);
        m << ".SS " << c.name << "\n" << roff(c.summary) << ".\n";
        if (!sub) continue;
        for (const CLI::Option* o : sub->get_options()) {
            if (o->get_name() == "--help") continue;
            std::string names;
            for (const std::string& s : o->get_snames()) names += (names.empty() ? "" : ", ") + ("-" + s);
            for (const std::string& l : o->get_lnames()) names += (names.empty() ? "" : ", ") + ("--" + l);
            if (o->get_positional()) names = o->get_name();
            m << ".TP\n\\fB" << roff(names) << "\\fR";
            if (!o->get_option_text().empty()) m << " \\fI" << roff(o->get_option_text()) << "\\fR";
            m << "\n" << roff(o->get_description()) << "\n";
        }
        if (!c.examples.empty()) {
            m << ".PP\nExamples:\n.nf\n";
            for (const char* e : c.examples) m << roff(e) << "\n";
            m << ".fi\n";
        }
    }
    m << ".SH ENVIRONMENT\n.TP\n\\fBVOLT_CPU\\fR\n"
      << roff("baseline, sse4, avx2 or avx512: the vector path to use, at most the widest the CPU runs "
              "(volt --version names the path in use)")
      << "\n";
    m << ".SH EXIT STATUS\n0 on success; 1 for an error in the input (one line naming the file, and the line "
         "and column where there is one); 2 for a usage error.\n";
    m << ".SH SEE ALSO\nThe README and docs/ of Volt's sources: the scene format, the .csg language, voxelizing.\n";
    return m.str();
}

std::string bashCompletion(const CLI::App& app) {
    std::ostringstream b;
    b << "# bash completion for volt (volt --bash-completion)\n_volt() {\n";
    b << "    local cur=${COMP_WORDS[COMP_CWORD]} opts\n";
    b << "    if [ \"$COMP_CWORD\" -eq 1 ]; then\n        COMPREPLY=($(compgen -W \"";
    for (const Command& c : commands()) b << c.name << " ";
    b << "help --help --version --man --bash-completion\" -- \"$cur\"))\n        return\n    fi\n";
    b << "    case ${COMP_WORDS[1]} in\n";
    for (const Command& c : commands()) {
        const CLI::App* sub = subcommand(app, c.name);
        if (!sub) continue;
        b << "    " << c.name << ") opts=\"";
        for (const CLI::Option* o : sub->get_options()) {
            for (const std::string& s : o->get_snames()) b << "-" << s << " ";
            for (const std::string& l : o->get_lnames()) b << "--" << l << " ";
        }
        b << "\" ;;\n";
    }
    b << "    help) COMPREPLY=($(compgen -W \"";
    for (const Command& c : commands()) b << c.name << " ";
    b << "\" -- \"$cur\")); return ;;\n    esac\n";
    b << "    if [[ $cur == -* ]]; then\n        COMPREPLY=($(compgen -W \"$opts\" -- \"$cur\"))\n    else\n"
         "        COMPREPLY=($(compgen -f -- \"$cur\"))\n    fi\n}\ncomplete -o filenames -F _volt volt\n";
    return b.str();
}

}  // namespace volt::tools
