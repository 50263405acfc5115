// SPDX-License-Identifier: MIT
// `lumigraph view FILE [--method M] [--basis B] [--size WxH] [--threads N] [method flags]`: the interactive viewer;
// `--replay PATH.json --screenshot-dir DIR` shows a camera path in the window and writes each displayed frame.
#include "camera_options.h"
#include "commands.h"
#include "frame_sequence.h"
#include "option_values.h"

#include "lumigraph/core/atomic_file.h"
#include "lumigraph/core/camera_json.h"
#include "lumigraph/core/error.h"
#include "lumigraph/io/container.h"
#include "lumigraph/render/renderer_registry.h"
#include "viewer/viewer.h"
#include "viewer/window.h"

#include <filesystem>
#include <memory>

namespace lumigraph::cli {
namespace {

struct ViewArgs {
    std::string input;
    std::string method = "rt";
    std::string basis = "bilinear";
    std::string depth = "plane";
    int depth_vote = auto_depth_vote_radius;
    std::string size = "512x512";
    int threads = 0;
    double fov_deg = 36;
    LensOptions lens;
    std::string replay;
    std::string screenshot_dir;
    std::string output_folder = ".";
    std::string stats_file;
    std::string window_shot;
    bool no_panel = false;
    bool overlay = false;
    bool full_while_moving = false;
    MethodFlags method_flags{renderer_methods()};
};

void run_view(const ViewArgs& a) {
    viewer::ViewerSettings s;
    s.method = method_option(a.method).name;
    s.basis = basis_option(a.basis);
    const CountPair size = count_pair_option(a.size, "--size", 16, max_image_side, "512x512");
    s.width = size.a;
    s.height = size.b;
    s.threads = threads_option(a.threads);
    s.depth_vote = depth_vote_option(a.depth_vote);
    if (!(a.fov_deg >= 1 && a.fov_deg <= 170)) fail("--fov {} is outside [1, 170] degrees", a.fov_deg);
    s.fov_deg = a.fov_deg;
    std::vector<Camera> lens_holder(1);
    a.lens.apply(lens_holder);
    s.focal_plane_z = lens_holder[0].focal_plane_z;
    s.aperture = lens_holder[0].aperture;
    // M cycles through every method, so each gets the flags that are its own; a flag no method takes is refused.
    for (const MethodSpec& m : renderer_methods()) {
        s.methods.push_back(m.name);
        s.options_by_method[m.name] = a.method_flags.values_for(m, /*skip_foreign=*/true);
    }
    (void)a.method_flags.values_for(method_option(a.method), /*skip_foreign=*/false);
    if (!a.screenshot_dir.empty() && a.replay.empty()) fail("--screenshot-dir goes with --replay");
    if (!std::filesystem::is_directory(a.output_folder)) fail("--output-folder '{}' is not a folder", a.output_folder);
    s.output_folder = a.output_folder;
    s.stats_file = a.stats_file;
    s.panel = !a.no_panel;
    s.overlay = a.overlay;
    s.reduce_while_moving = !a.full_while_moving;
    s.window_shot = a.window_shot;
    if (!a.window_shot.empty() && a.replay.empty()) fail("--window-shot goes with --replay (Ctrl+S in the window)");

    if (const std::string problem = viewer::display_problem(); !problem.empty())
        fail("view needs a display: {}; `lumigraph render` works without one", problem);

    std::optional<FrameSequence> seq;
    if (!a.replay.empty()) {
        if (a.screenshot_dir.empty()) {
            check_outputs({a.stats_file, a.window_shot}, {a.input, a.replay});
            s.replay = read_camera_path_file(a.replay);
        } else {
            seq.emplace(resolve_frame_sequence(CameraOptions{}, a.replay, a.screenshot_dir,
                                               {a.stats_file, a.window_shot}, {a.input}));
            s.replay = seq->cameras;
            s.replay_outputs = seq->outputs;
        }
        a.lens.apply(s.replay); // as render --path applies them
        s.width = s.replay.front().width;
        s.height = s.replay.front().height;
    } else if (!a.stats_file.empty()) {
        check_outputs({a.stats_file}, {a.input});
    }
    const LightField lf = read_light_field(a.input);
    s.depth = depth_source_option(a.depth, lf, a.input);
    viewer::run_viewer(lf, s);
}

} // namespace

void add_view_command(CLI::App& app) {
    auto args = std::make_shared<ViewArgs>();
    CLI::App* cmd = app.add_subcommand(
        "view",
        "interactive viewer (a window on an X display): drag to orbit, right-drag to pan, scroll to dolly, "
        "WASD/QE to fly, 1-4 basis, M method, Z depth maps, R reset, Shift+S screenshot (Ctrl+S: the window), P record "
        "path, O slab overlay, H panel, Esc quit");
    cmd->add_option("file", args->input, "light field container (.h5)")->required();
    cmd->add_option("--method", args->method, "first method (M cycles): " + renderer_method_names())
        ->capture_default_str();
    cmd->add_option("--basis", args->basis, "first ST basis (1-4 choose): " + basis_names())->capture_default_str();
    cmd->add_option("--depth", args->depth,
                    "first depth (Z toggles): plane (the UV plane) or stored (the file's depth maps; no lens then)")
        ->capture_default_str();
    cmd->add_option("--depth-vote", args->depth_vote, depth_vote_help("with the depth maps"))->capture_default_str();
    cmd->add_option("--size", args->size, "window and full-size frame WxH (the frame follows the window)")
        ->capture_default_str();
    cmd->add_option("--threads", args->threads, "worker threads (0 = all cores)")->capture_default_str();
    cmd->add_option("--fov", args->fov_deg, "vertical field of view in degrees")->capture_default_str();
    args->lens.add_to(*cmd);
    cmd->add_option("--replay", args->replay,
                    "camera path JSON: show each camera in the window, write each displayed frame, then exit");
    cmd->add_option("--screenshot-dir", args->screenshot_dir, "with --replay: the folder for frame_NNNN.png");
    cmd->add_option("--output-folder", args->output_folder, "where Shift+S screenshots and P paths go")
        ->capture_default_str();
    cmd->add_option("--stats", args->stats_file,
                    "at exit, write the frames shown (as `render --stats`), each one's camera and input-to-photon "
                    "time, and the panel's last readout to this JSON file");
    cmd->add_option("--window-shot", args->window_shot,
                    "with --replay: also write the window as drawn at the last frame (panel included) to this PNG");
    cmd->add_flag("--overlay", args->overlay, "start with the slab overlay on (O toggles it)");
    cmd->add_flag("--full-while-moving", args->full_while_moving,
                  "render every frame at full size, also while the view moves (for measurements)");
    cmd->add_flag("--no-panel", args->no_panel, "start with the panel hidden (H shows it)");
    args->method_flags.add_to(*cmd);
    cmd->callback([args] { run_view(*args); });
}

} // namespace lumigraph::cli
