// SPDX-License-Identifier: MIT
// The lumigraph CLI: parses, calls the library, maps every failure to one line on stderr and exit code 1
// (130 after Ctrl-C, which stops long work at the next block).
#include "commands.h"

#include "lumigraph/core/error.h"
#include "lumigraph/core/interrupt.h"

#include <cstdio>
#include <exception>
#include <string>

namespace {

/// CLI11 turns an empty value of a number option into 0 (`--threads ''`): every valued option refuses ""
/// instead.
void refuse_empty_values(CLI::App& app) {
    for (CLI::Option* option : app.get_options())
        if (option->get_type_size_max() > 0)
            option->check(CLI::Validator(
                [](std::string& value) { return value.empty() ? std::string("an empty value") : std::string(); }, "",
                "not empty"));
    for (CLI::App* sub : app.get_subcommands({})) refuse_empty_values(*sub);
}

/// One line: newlines and other control bytes of a message (user paths included) become spaces.
std::string one_line(std::string text) {
    for (char& c : text)
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
    return text;
}

/// CLI11 says only "A subcommand is required" for `lumigraph typo`: name the word and the choices.
std::string unknown_subcommand(CLI::App& app, int argc, char** argv) {
    if (argc < 2 || argv[1][0] == '-') return {};
    const std::string word = argv[1];
    std::string names;
    for (CLI::App* sub : app.get_subcommands({})) {
        if (sub->check_name(word)) return {};
        names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    return "'" + word + "' is not a subcommand; expected one of: " + names;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"lumigraph: reconstruct new views from 4D light fields (Lumigraphs)"};
    app.require_subcommand(1);
    lumigraph::cli::add_render_command(app);
    lumigraph::cli::add_path_command(app);
    lumigraph::cli::add_bench_command(app);
    lumigraph::cli::add_montage_command(app);
    lumigraph::cli::add_synth_command(app);
    lumigraph::cli::add_depth_command(app);
    lumigraph::cli::add_truth_command(app);
    lumigraph::cli::add_compare_command(app);
    lumigraph::cli::add_info_command(app);
    lumigraph::install_interrupt_handlers();
    lumigraph::cli::add_gl_info_command(app);
    lumigraph::cli::add_analyze_command(app);
    lumigraph::cli::add_import_command(app);
    lumigraph::cli::add_evaluate_command(app);
    lumigraph::cli::add_compress_command(app);
    lumigraph::cli::add_decompress_command(app);
#ifdef LUMIGRAPH_HAVE_VIEWER
    lumigraph::cli::add_view_command(app);
#endif
    refuse_empty_values(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) return app.exit(e); // --help, --help-all
        if (const std::string what = unknown_subcommand(app, argc, argv); !what.empty()) {
            std::fprintf(stderr, "lumigraph: %s\n", one_line(what).c_str());
            return 1;
        }
        // The README's promise for bad input holds for parser errors too: exit 1, one line naming the option.
        // CLI11 quotes the value it could not take: a long one is cut (messages never echo unbounded input).
        std::fprintf(stderr, "lumigraph: %s (see --help)\n", one_line(lumigraph::excerpt(e.what(), 300)).c_str());
        return 1;
    } catch (const lumigraph::Interrupted& e) {
        std::fprintf(stderr, "lumigraph: %s\n", one_line(e.what()).c_str());
        return 130;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "lumigraph: %s\n", one_line(e.what()).c_str());
        return 1;
    }
    return 0;
}
