// SPDX-License-Identifier: MIT
// Hostile inputs and situations, one test per class (issue #12): parser errors, JSON nested without bound,
// special files and endless inputs, outputs checked before any write, temporary names, absurd numbers, work that
// is bounded before it starts. Every
// refusal is exit code 1 and one line on stderr, within seconds (a `timeout` turns a hang into a failure).
#include "support/cli_run.h"

#include "lumigraph/core/atomic_file.h"
#include "lumigraph/core/image.h"
#include "lumigraph/io/png_file.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace lumigraph;
using namespace lumigraph::test;
namespace fs = std::filesystem;

namespace {

struct Folder {
    fs::path dir;
    explicit Folder(const std::string& name)
        : dir(fs::temp_directory_path() / ("lumigraph_hostile_" + name + "_" + std::to_string(::getpid()))) {
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    ~Folder() { fs::remove_all(dir); }
    std::string operator/(const std::string& name) const { return (dir / name).string(); }
};

/// The CLI under a 60 s timeout (exit 124 if it hangs), stdout and stderr together.
CliResult run_bounded(const std::string& args) {
    return run_cli(args, "timeout 60 ");
}

/// Exit code 1 and exactly one line, "lumigraph: ...", that contains `expected`; short (it echoes no input).
void expect_refused(const std::string& args, const std::string& expected) {
    const CliResult r = run_bounded(args);
    EXPECT_EQ(r.exit_code, 1) << args << "\n" << r.output;
    EXPECT_EQ(r.output.rfind("lumigraph: ", 0), 0u) << args << "\n" << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << args << "\n" << r.output;
    EXPECT_LT(r.output.size(), 1000u) << args;
    EXPECT_NE(r.output.find(expected), std::string::npos) << args << "\nexpected: " << expected << "\n" << r.output;
}

std::string slurp(const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

} // namespace

TEST(Hostile, EveryParserErrorIsExitOneAndOneLineNamingTheOption) {
    LUMIGRAPH_REQUIRE_CLI();
    Folder f("parser");
    const std::string out = " -o " + (f / "p.json");
    expect_refused("path orbit --frames abc" + out, "--frames");
    expect_refused("path orbit --frames 2147483648" + out, "--frames");
    expect_refused("path orbit --frames " + std::string(100000, '9') + out, "--frames"); // cut, not echoed
    expect_refused("path orbit --no-such-option 3" + out, "--no-such-option");
    expect_refused("path orbit" + out + " --frames", "--frames");
    expect_refused("path orbit --frames ''" + out, "--frames");
    expect_refused("synth --scene plane --threads '' -o " + (f / "x.h5"), "--threads");
    expect_refused("synth --scene plane --threads abc -o " + (f / "x.h5"), "--threads");
    expect_refused("no-such-subcommand", "no-such-subcommand");
    expect_refused("render x.h5 --camera " + (f / "nope.json") + " -o " + (f / "o.png"), "nope.json");
    expect_refused("render", "file");
    // A message that holds a newline (here: a file name) still takes one line.
    expect_refused("info '" + (f / "two\nlines.h5") + "'", "lines.h5");
    // --help is no error.
    const CliResult help = run_bounded("path --help");
    EXPECT_EQ(help.exit_code, 0) << help.output;
    EXPECT_FALSE(fs::exists(f / "p.json"));
}

TEST(Hostile, JsonNestedWithoutBoundIsRefusedInOneLine) {
    LUMIGRAPH_REQUIRE_CLI();
    Folder f("json");
    const std::string deep = std::string(100000, '[') + std::string(100000, ']');
    write_text_atomically(f / "deep.json", deep);
    write_text_atomically(f / "deep_field.json", R"({"eye":)" + deep + "}");
    fs::create_directories(f.dir / "rig");
    write_text_atomically(f / "rig/grid.json", R"({"columns":)" + deep + R"(,"rows":2})");
    // A long value inside an error message is shortened: messages never echo unbounded input.
    fs::create_directories(f.dir / "rig_long");
    write_text_atomically(f / "rig_long/grid.json", R"({"columns":")" + std::string(100000, 'x') + R"(","rows":2})");
    const std::string o = " -o " + (f / "o.png");
    expect_refused("render x.h5 --camera " + (f / "deep.json") + o, "nested deeper");
    expect_refused("render x.h5 --camera " + (f / "deep_field.json") + o, "nested deeper");
    expect_refused("render x.h5 --path " + (f / "deep.json") + " -o " + (f / "frames"), "nested deeper");
    expect_refused("import " + (f / "rig") + " --format grid -o " + (f / "x.h5"), "nested deeper");
    expect_refused("import " + (f / "rig_long") + " --format grid -o " + (f / "x.h5"), "columns");
    EXPECT_FALSE(fs::exists(f / "frames"));
}

TEST(Hostile, SpecialFilesAndEndlessInputsAreRefusedAtOnce) {
    LUMIGRAPH_REQUIRE_CLI();
    Folder f("special");
    ASSERT_EQ(::mkfifo((f / "fifo").c_str(), 0600), 0);
    ASSERT_EQ(run_cli("synth --scene plane --st 2x2 --uv 8x8 -o " + (f / "good.h5")).exit_code, 0);
    // A text input over the cap is refused from its size, before it is read (a sparse file: no disk used).
    { std::ofstream big(f / "big.json"); }
    fs::resize_file(f / "big.json", max_text_input_bytes + 1);
    // Folders whose metadata file is a FIFO or endless.
    for (const char* rig : {"grid_fifo", "grid_zero", "hci_fifo"}) fs::create_directories(f.dir / rig);
    ASSERT_EQ(::mkfifo((f / "grid_fifo/grid.json").c_str(), 0600), 0);
    fs::create_symlink("/dev/zero", f.dir / "grid_zero/grid.json");
    ASSERT_EQ(::mkfifo((f / "hci_fifo/parameters.cfg").c_str(), 0600), 0);

    const std::string good = f / "good.h5", o = " -o " + (f / "o.png");
    for (const std::string& special : {f / "fifo", std::string("/dev/zero")}) {
        const std::string what = special == "/dev/zero" ? "a device" : "a FIFO";
        expect_refused("render " + good + " --camera " + special + o, what);
        expect_refused("render " + good + " --path " + special + " -o " + (f / "frames"), what);
        expect_refused("compare " + special + " " + special, what);
        expect_refused("montage " + special + o, what);
        expect_refused("info " + special, special);
    }
    expect_refused("render " + good + " --camera " + (f / "big.json") + o, "64 MiB");
    expect_refused("import " + (f / "grid_fifo") + " --format grid -o " + (f / "x.h5"), "a FIFO");
    expect_refused("import " + (f / "grid_zero") + " --format grid -o " + (f / "x.h5"), "a device");
    expect_refused("import " + (f / "hci_fifo") + " --format hci -o " + (f / "x.h5"), "a FIFO");
    for (const char* name : {"o.png", "frames", "x.h5"}) EXPECT_FALSE(fs::exists(f.dir / name)) << name;
}

TEST(Hostile, OutputsAreCheckedBeforeAnyWrite) {
    LUMIGRAPH_REQUIRE_CLI();
    Folder f("outputs");
    const std::string good = f / "good.h5";
    ASSERT_EQ(run_cli("synth --scene plane --st 2x2 --uv 8x8 -o " + good).exit_code, 0);
    ASSERT_EQ(run_cli("path orbit --frames 2 --size 8x8 -o " + (f / "p.json")).exit_code, 0);
    write_text_atomically(f / "side.png", "the user's earlier file");
    const std::string cam = " --eye 0,0,3 --look-at 0,0,0 --size 8x8";
    // A later output that cannot be written: the first one is not replaced.
    expect_refused("render " + good + cam + " -o " + (f / "side.png") + " --stats /nonexistent/s.json", "/nonexistent");
    expect_refused("render " + good + " --method sw" + cam + " -o " + (f / "side.png") +
                       " --dump-intermediate /nonexistent/d.png",
                   "/nonexistent");
    EXPECT_EQ(slurp(f / "side.png"), "the user's earlier file");
    // Special files are never replaced by a regular file.
    ASSERT_EQ(::mkfifo((f / "fifo").c_str(), 0600), 0);
    fs::create_symlink("/dev/null", f.dir / "devnull");
    expect_refused("path orbit -o " + (f / "fifo"), "a FIFO");
    expect_refused("path orbit -o " + (f / "devnull"), "a device");
    EXPECT_TRUE(fs::is_fifo(f / "fifo"));
    EXPECT_TRUE(fs::is_symlink(f / "devnull"));
    // An output that is also an input.
    const auto h5_bytes = fs::file_size(good);
    expect_refused("path orbit --light-field " + good + " -o " + good, "also an input");
    expect_refused("render " + good + cam + " -o " + good, "also an input");
    expect_refused("montage " + (f / "side.png") + " -o " + (f / "side.png"), "also an input");
    expect_refused("render " + good + " --path " + (f / "p.json") + " -o " + (f.dir / "frames").string() + " --stats " +
                       (f / "p.json"),
                   "also an input");
    EXPECT_EQ(fs::file_size(good), h5_bytes);
    EXPECT_EQ(slurp(f / "side.png"), "the user's earlier file");
    // A failed sequence leaves no folder it made (nested ones included).
    expect_refused("render " + (f / "missing.h5") + " --path " + (f / "p.json") + " -o " + (f / "newframes"),
                   "missing.h5");
    expect_refused("render " + (f / "missing.h5") + " --path " + (f / "p.json") + " -o " + (f / "a/b/c"), "missing.h5");
    EXPECT_FALSE(fs::exists(f / "newframes"));
    EXPECT_FALSE(fs::exists(f / "a"));
}

// A file-size limit (SIGXFSZ ignored) fails writes as a full disk does, without needing a small file system.
TEST(Hostile, AFullDiskEndsInOneLineAndKeepsTheEarlierFile) {
    LUMIGRAPH_REQUIRE_CLI();
    Folder f("full");
    const std::string out = f / "out.h5";
    ASSERT_EQ(run_cli("synth --scene plane --st 2x2 --uv 8x8 -o " + out).exit_code, 0);
    const std::string before = slurp(out);
    for (const char* command : {"synth --scene plane --st 8x8 --uv 128x128 --threads 2", "path orbit --frames 20000"}) {
        const std::string target = std::string(command).rfind("path", 0) == 0 ? f / "p.json" : out;
        // stderr only: synth reports on stdout before it writes.
        const CliResult r = run_cli(std::string(command) + " -o " + target,
                                    "trap '' XFSZ; ulimit -f 1024; exec timeout 60 ", " 2>&1 >/dev/null");
        EXPECT_EQ(r.exit_code, 1) << command << "\n" << r.output;
        EXPECT_EQ(r.output.rfind("lumigraph: ", 0), 0u) << r.output;
        EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
        EXPECT_NE(r.output.find(target), std::string::npos) << r.output;
    }
    EXPECT_EQ(slurp(out), before);
    EXPECT_FALSE(fs::exists(f / "p.json"));
    for (const auto& e : fs::directory_iterator(f.dir))
        EXPECT_EQ(e.path().filename().string().find(".lumigraph-tmp."), std::string::npos) << e.path();
}

TEST(Hostile, TemporaryNamesFitAndOnlyTheProjectsOwnAreSwept) {
    LUMIGRAPH_REQUIRE_CLI();
    Folder f("temporaries");
    // The user's own file that merely looks like an old temporary, and a real leftover of a dead writer.
    const std::string users = f / "p.json.tmp.999999999.keep";
    write_text_atomically(users, "mine");
    const std::string leftover = f / ".lumigraph-tmp.999999999.0123abcd.p.json";
    write_text_atomically(leftover, "half-written");
    const std::string other = f / ".lumigraph-tmp.999999999.0123abcd.other.json";
    write_text_atomically(other, "another target's");
    ASSERT_EQ(run_bounded("path orbit --frames 2 -o " + (f / "p.json")).exit_code, 0);
    EXPECT_EQ(slurp(users), "mine");
    EXPECT_FALSE(fs::exists(leftover));
    EXPECT_TRUE(fs::exists(other));
    // A name of 250 bytes: its temporary name must still fit in 255.
    const std::string long_name = f / (std::string(245, 'n') + ".json");
    const CliResult r = run_bounded("path orbit --frames 2 -o " + long_name);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(fs::exists(long_name));
    for (const auto& e : fs::directory_iterator(f.dir))
        EXPECT_EQ(e.path().filename().string().find(".lumigraph-tmp.999999999.0123abcd.p"), std::string::npos);
}

TEST(Hostile, JsonOutputEscapesNamesThatAreNotUtf8) {
    LUMIGRAPH_REQUIRE_CLI();
    Folder f("utf8");
    const std::string bad = f / "bad\xff\xfe.h5";
    ASSERT_EQ(run_cli("synth --scene plane --st 2x2 --uv 8x8 -o '" + bad + "'").exit_code, 0);
    const CliResult info = run_bounded("info --json '" + bad + "'");
    ASSERT_EQ(info.exit_code, 0) << info.output;
    const auto j = nlohmann::json::parse(info.output);
    EXPECT_NE(j.at("file").get<std::string>().find("bad\\xFF\\xFE.h5"), std::string::npos) << info.output;
    fs::create_directories(f.dir / "a");
    fs::create_directories(f.dir / "b");
    for (const char* side : {"a", "b"})
        ASSERT_EQ(
            run_cli("truth --scene plane --eye 0,0,3 --look-at 0,0,0 --size 8x8 -o '" + (f / side) + "/x\xff.png'")
                .exit_code,
            0);
    const CliResult cmp = run_bounded("compare --json " + (f / "a") + " " + (f / "b"));
    ASSERT_EQ(cmp.exit_code, 0) << cmp.output;
    EXPECT_EQ(nlohmann::json::parse(cmp.output).at("frames").at(0).at("name"), "x\\xFF.png") << cmp.output;
}

std::uint32_t crc32_of(const std::string& bytes) {
    std::uint32_t c = 0xFFFFFFFFu;
    for (unsigned char b : bytes) {
        c ^= b;
        for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
    }
    return ~c;
}

std::string big_endian(std::uint32_t v) {
    return {char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
}

// A 2 MB file whose valid PNG header claims 20000x20000 RGBA pixels (1.5 GiB decoded): refused from the
// header.
TEST(Hostile, ImagesAreBudgetedFromTheHeaderBeforeDecoding) {
    LUMIGRAPH_REQUIRE_CLI();
    Folder f("budget");
    const std::string ihdr = "IHDR" + big_endian(20000) + big_endian(20000) + std::string("\x08\x06\x00\x00\x00", 5);
    std::string png = "\x89PNG\r\n\x1a\n" + big_endian(13) + ihdr + big_endian(crc32_of(ihdr));
    const std::uint32_t idat = 2u << 20; // junk data: the header alone must refuse it
    png += big_endian(idat) + "IDAT" + std::string(idat + 4, '\0');
    write_text_atomically(f / "claims.png", png);
    const auto start = std::chrono::steady_clock::now();
    expect_refused("compare " + (f / "claims.png") + " " + (f / "claims.png"), "20000x20000 pixels would take");
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
}

TEST(Hostile, AbsurdNumbersNameTheirOption) {
    LUMIGRAPH_REQUIRE_CLI();
    Folder f("numbers");
    expect_refused("render x.h5 --eye 0,0,3 --look-at 0,0,0 --size 8x8 --fov 1e-300 -o " + (f / "o.png"),
                   "--fov 1e-300");
    expect_refused("path orbit --fov 1e-300 -o " + (f / "p.json"), "--fov");
    fs::create_directories(f.dir / "stanford");
    expect_refused("import " + (f / "stanford") + " --format stanford --distance inf -o " + (f / "x.h5"),
                   "--distance inf");
    // Slabs that each fit in memory but together do not are refused before synthesis.
    const double memory = double(::sysconf(_SC_PHYS_PAGES)) * double(::sysconf(_SC_PAGE_SIZE));
    const double per_node = 16384.0 * 16384.0 * 4; // bytes of one 16384^2 node image
    const int k = std::max(2, int(std::ceil(std::sqrt(memory / 3 / per_node))));
    if (double(k) * k * per_node < memory) { // else one slab alone is refused, which holds nothing here
        const std::string st = std::to_string(k) + "x" + std::to_string(k);
        expect_refused("synth --scene plane --st " + st + " --uv 16384x16384 --slabs 6 -o " + (f / "x.h5"),
                       "6 slab(s) of samples need");
    }
    // Messages that used to name no file.
    ASSERT_EQ(run_cli("synth --scene plane --st 2x2 --uv 8x8 -o " + (f / "small.h5")).exit_code, 0);
    expect_refused("evaluate " + (f / "small.h5"), f / "small.h5");
    EXPECT_FALSE(fs::exists(f / "x.h5"));
}

namespace {

/// The CLI's peak resident memory in bytes (wait4's ru_maxrss) and its exit code, output discarded.
std::pair<long long, int> peak_memory_of(const std::vector<std::string>& args) {
    std::vector<std::string> argv_s{LUMIGRAPH_CLI};
    argv_s.insert(argv_s.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : argv_s) argv.push_back(a.data());
    argv.push_back(nullptr);
    const pid_t pid = ::fork();
    if (pid == 0) {
        std::freopen("/dev/null", "w", stdout);
        ::execv(LUMIGRAPH_CLI, argv.data());
        ::_exit(127);
    }
    int status = 0;
    rusage usage{};
    ::wait4(pid, &status, 0, &usage);
    return {usage.ru_maxrss * 1024LL, WIFEXITED(status) ? WEXITSTATUS(status) : -1};
}

} // namespace

// Work whose size a small input sets is bounded before it starts: `compare` holds its two images and O(width) more
// (two 8192^2 PNGs of 8 KB used to take 3.6 GiB in SSIM's full-size moment planes), and gl refuses, at once, a node
// grid it would draw one quad per node of (4096x4096 nodes of 1x1 samples took 124 s and 6.1 GiB for a 16x16 frame).
TEST(Hostile, WorkIsBoundedBeforeItStarts) {
    LUMIGRAPH_REQUIRE_CLI();
    Folder f("bounded");
    Image a(2048, 2048), b(2048, 2048);
    for (int y = 0; y < 2048; ++y)
        for (int x = 0; x < 2048; ++x) {
            a.at(x, y) = {std::uint8_t(x), std::uint8_t(y), std::uint8_t(x ^ y), 255};
            b.at(x, y) = {std::uint8_t(x + (y & 3)), std::uint8_t(y), std::uint8_t(x ^ y), 255};
        }
    write_png(f / "a.png", a);
    write_png(f / "b.png", b);
    const auto [peak, code] = peak_memory_of({"compare", f / "a.png", f / "b.png"});
    EXPECT_EQ(code, 0);
#if !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__) // they add shadow memory and quarantine
    const long long images = 2LL * 2048 * 2048 * 4;
    EXPECT_LT(peak, images + (48LL << 20)) << "compare's peak memory against its two images' " << images << " bytes";
#endif

    // 1025x1025 nodes: just over gl's 2^20 tiles; rt renders the same file.
    ASSERT_EQ(run_cli("synth --scene plane --st 1025x1025 --uv 1x1 -o " + (f / "nodes.h5")).exit_code, 0);
    const std::string view = " --eye 0,0,3 --look-at 0,0,0 --fov 40 --size 16x16 -o ";
    const auto start = std::chrono::steady_clock::now();
    expect_refused("render " + (f / "nodes.h5") + " --method gl" + view + (f / "gl.png"),
                   "1050625 tiles, more than the 1048576 one frame can draw");
    ASSERT_EQ(run_cli("path orbit --frames 2 --size 16x16 -o " + (f / "orbit.json")).exit_code, 0);
    expect_refused("analyze " + (f / "nodes.h5") + " --path " + (f / "orbit.json"), "--method rt or sw");
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
    EXPECT_FALSE(fs::exists(f / "gl.png"));
    EXPECT_EQ(run_cli("render " + (f / "nodes.h5") + " --method rt" + view + (f / "rt.png")).exit_code, 0);
}
