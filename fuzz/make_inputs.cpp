// SPDX-License-Identifier: MIT
// Writes a fixed list of mutated inputs for fuzz/smoke.sh: input i depends only on the seed files, i and the
// seed, never on timing, coverage or the toolchain, so every run on every machine replays the same bytes.
// Usage: make_inputs SEED_DIR OUT_DIR COUNT MAX_LEN [SEED]
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using Bytes = std::vector<std::uint8_t>;

namespace {

// splitmix64: its output is defined bit for bit (std::uniform_int_distribution's is not).
struct Random {
    std::uint64_t state;
    std::uint64_t next() {
        std::uint64_t z = (state += 0x9e3779b97f4a7c15u);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
        return z ^ (z >> 31);
    }
    std::size_t below(std::size_t n) { return n == 0 ? 0 : std::size_t(next() % n); }
};

// Values that sit on parsers' edges; written as 1, 2, 4 or 8 little-endian bytes (HDF5's sizes and
// addresses).
constexpr std::uint64_t interesting[] = {
    0,          1,          2,          0x7f,       0x80,  0xff, 0x100, 0x7fff, 0x8000, 0xffff, 0x10000,    0x7fffffff,
    0x80000000, 0xffffffff, 1ull << 32, ~0ull >> 1, ~0ull, 16,   64,    512,    4096,   65536,  1ull << 20, 1ull << 40};

void mutate(Bytes& b, const std::vector<Bytes>& seeds, Random& r) {
    const std::size_t at = r.below(b.size());
    switch (r.below(8)) {
    case 0: // flip a bit
        if (!b.empty()) b[at] ^= std::uint8_t(1u << r.below(8));
        break;
    case 1: // a random byte
        if (!b.empty()) b[at] = std::uint8_t(r.next());
        break;
    case 2: { // an interesting value, 1-8 bytes wide
        const std::size_t width = std::size_t(1) << r.below(4);
        const std::uint64_t v = interesting[r.below(std::size(interesting))];
        for (std::size_t k = 0; k < width && at + k < b.size(); ++k) b[at + k] = std::uint8_t(v >> (8 * k));
        break;
    }
    case 3: // a small step up or down
        if (!b.empty()) b[at] = std::uint8_t(b[at] + std::uint8_t(r.below(33)) - 16);
        break;
    case 4: // erase a run
        b.erase(b.begin() + std::ptrdiff_t(at), b.begin() + std::ptrdiff_t(std::min(b.size(), at + 1 + r.below(32))));
        break;
    case 5: { // insert random bytes
        Bytes run(1 + r.below(16));
        for (std::uint8_t& c : run) c = std::uint8_t(r.next());
        b.insert(b.begin() + std::ptrdiff_t(at), run.begin(), run.end());
        break;
    }
    case 6: { // copy a run over another place in the same input
        const std::size_t from = r.below(b.size()), n = std::min(1 + r.below(64), b.size() - from);
        for (std::size_t k = 0; k < n && at + k < b.size(); ++k) b[at + k] = b[from + k];
        break;
    }
    default: { // cut here, or continue with another seed's tail
        const Bytes& other = seeds[r.below(seeds.size())];
        b.resize(at);
        if (r.below(2)) b.insert(b.end(), other.begin() + std::ptrdiff_t(r.below(other.size())), other.end());
        break;
    }
    }
}

} // namespace

int main(int argc, char** argv) {
    if (argc < 5) {
        std::fprintf(stderr, "usage: make_inputs SEED_DIR OUT_DIR COUNT MAX_LEN [SEED]\n");
        return 2;
    }
    const fs::path seed_dir = argv[1], out = argv[2];
    const long count = std::atol(argv[3]);
    const std::size_t max_len = std::size_t(std::atol(argv[4]));
    const std::uint64_t seed = argc > 5 ? std::strtoull(argv[5], nullptr, 10) : 1;
    std::vector<fs::path> names;
    for (const auto& e : fs::directory_iterator(seed_dir))
        if (e.is_regular_file()) names.push_back(e.path());
    std::sort(names.begin(), names.end()); // directory order differs between file systems
    std::vector<Bytes> seeds;
    for (const fs::path& p : names) {
        std::ifstream in(p, std::ios::binary);
        seeds.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    if (seeds.empty()) {
        std::fprintf(stderr, "make_inputs: no seed files in %s\n", seed_dir.c_str());
        return 1;
    }
    fs::create_directories(out);
    for (long i = 0; i < count; ++i) {
        Random r{seed * 0x100000001b3u + std::uint64_t(i)};
        Bytes b = seeds[r.below(seeds.size())];
        for (std::size_t m = 1 + r.below(4); m > 0; --m) mutate(b, seeds, r);
        b.resize(std::min(b.size(), max_len));
        char name[32];
        std::snprintf(name, sizeof name, "input_%05ld", i);
        std::ofstream(out / name, std::ios::binary)
            .write(reinterpret_cast<const char*>(b.data()), std::streamsize(b.size()));
    }
    return 0;
}
