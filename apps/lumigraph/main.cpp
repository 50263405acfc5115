// SPDX-License-Identifier: MIT
// The lumigraph CLI: parses, calls the library, maps every failure to one line on stderr and exit code 1
// (130 after Ctrl-C, which stops long work at the next block).
#include "commands.h"

#include "lumigraph/core/error.h"
#include "lumigraph/core/interrupt.h"

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
    CLI::App app{"lumigraph: reconstruct new views from 4D light fields (Lumigraphs)"};
    app.require_subcommand(1);
    lumigraph::cli::add_render_command(app);
    lumigraph::cli::add_path_command(app);
    lumigraph::cli::add_bench_command(app);
    lumigraph::cli::add_montage_command(app);
    lumigraph::cli::add_synth_command(app);
    lumigraph::cli::add_truth_command(app);
    lumigraph::cli::add_compare_command(app);
    lumigraph::cli::add_info_command(app);
    lumigraph::install_interrupt_handlers();
    lumigraph::cli::add_gl_info_command(app);
    lumigraph::cli::add_analyze_command(app);
    lumigraph::cli::add_import_command(app);
    lumigraph::cli::add_evaluate_command(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    } catch (const lumigraph::Interrupted& e) {
        std::fprintf(stderr, "lumigraph: %s\n", e.what());
        return 130;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "lumigraph: %s\n", e.what());
        return 1;
    }
    return 0;
}
