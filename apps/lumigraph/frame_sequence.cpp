// SPDX-License-Identifier: MIT
// Camera sequences on the command line.
#include "frame_sequence.h"

#include "lumigraph/core/atomic_file.h"
#include "lumigraph/core/camera_json.h"
#include "lumigraph/core/error.h"

#include <fmt/format.h>

#include <exception>
#include <filesystem>

namespace lumigraph::cli {

namespace fs = std::filesystem;

CreatedFolders::CreatedFolders(CreatedFolders&& other) noexcept
    : m_made(std::move(other.m_made)), m_exceptions(other.m_exceptions) {
    other.m_made.clear();
}

CreatedFolders::~CreatedFolders() {
    if (std::uncaught_exceptions() <= m_exceptions) return;
    std::error_code ec;
    for (auto it = m_made.rbegin(); it != m_made.rend(); ++it) fs::remove(*it, ec); // fails, as it should, if not empty
}

void CreatedFolders::create(const std::string& path) {
    std::vector<std::string> missing;
    std::error_code ec;
    for (fs::path p = fs::path(path).lexically_normal(); !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
        missing.insert(missing.begin(), p.string());
        if (p == p.parent_path()) break;
    }
    fs::create_directories(path, ec);
    for (const std::string& m : missing)
        if (fs::is_directory(m)) m_made.push_back(m);
    if (ec || !fs::is_directory(path))
        fail("{}: cannot create the output folder for --path: {}", path, ec ? ec.message() : "not a folder");
}

FrameSequence resolve_frame_sequence(const CameraOptions& camera, const std::string& path_file,
                                     const std::string& output, const std::vector<std::string>& other_outputs,
                                     std::vector<std::string> inputs) {
    FrameSequence seq;
    inputs.push_back(camera.camera_file);
    inputs.push_back(path_file);
    std::vector<std::string> outputs = other_outputs;
    if (path_file.empty()) {
        seq.cameras.push_back(camera.resolve());
        seq.outputs.push_back(output);
        outputs.push_back(output);
        check_outputs(outputs, inputs);
        return seq;
    }
    if (camera.given()) fail("give either --path or a camera, not both");
    check_outputs(other_outputs, inputs);
    seq.cameras = read_camera_path_file(path_file);
    if (output.empty()) { // frames not written
        seq.outputs.assign(seq.cameras.size(), std::string());
        return seq;
    }
    seq.folders.create(output);
    for (std::size_t i = 0; i < seq.cameras.size(); ++i)
        seq.outputs.push_back((fs::path(output) / fmt::format("frame_{:04}.png", i)).string());
    outputs.insert(outputs.end(), seq.outputs.begin(), seq.outputs.end());
    check_outputs(outputs, inputs);
    return seq;
}

} // namespace lumigraph::cli
