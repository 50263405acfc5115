// SPDX-License-Identifier: MIT
// libFuzzer target: the container reader (every attribute, the slabs group, each samples dataset, the
// mapping).
#include "fuzz_file.h"

#include "lumigraph/core/error.h"
#include "lumigraph/io/container_isolation.h"
#include "lumigraph/io/hdf5_handle.h"

#include <array>
#include <cstdio>
#include <cstdlib>

using namespace lumigraph;

namespace {

// Larger light fields are only validated, not loaded: a small compressed file may describe gigabytes of
// samples.
constexpr std::uint64_t max_loaded_bytes = 64u << 20;
volatile unsigned g_sink; // keeps the touched samples alive

// LUMIGRAPH_FUZZ_IN_PROCESS=1 skips the child: faster, and HDF5's own crashes then stop the fuzzer (for
// triage).
bool in_process_only() {
    static const bool v = [] {
        const char* e = std::getenv("LUMIGRAPH_FUZZ_IN_PROCESS");
        return e && *e && *e != '0';
    }();
    return v;
}

// Reads what read_light_field reads, in this process; returns the Error text, empty on success.
std::string read_in_process(const std::string& path) {
    try {
        const ContainerInfo info = detail::read_container_info_in_process(path);
        if (info.sample_bytes > max_loaded_bytes) return {};
        const LightField light_field = detail::read_light_field_in_process(path);
        unsigned sum = 0; // touch both ends of every slab: the views must lie inside the mapping
        for (int i = 0; i < light_field.slab_count(); ++i) {
            const Slab& s = light_field.slab(i);
            const auto* bytes = reinterpret_cast<const unsigned char*>(s.samples());
            sum += bytes[0] + bytes[s.geometry().sample_bytes() - 1];
        }
        g_sink = sum;
        return {};
    } catch (const Error& e) {
        return e.what();
    }
}

// Open HDF5 identifiers of the kinds we create: each input must close all it opened (LeakSanitizer cannot see
// this: HDF5 frees everything at exit, and its frames stop the fast unwinder).
std::array<long long, 7> open_identifiers() {
    std::array<long long, 7> counts{};
    const H5I_type_t types[7] = {H5I_FILE,    H5I_GROUP, H5I_DATATYPE,   H5I_DATASPACE,
                                 H5I_DATASET, H5I_ATTR,  H5I_GENPROP_LST};
    for (std::size_t i = 0; i < counts.size(); ++i) {
        hsize_t n = 0;
        H5Inmembers(types[i], &n);
        counts[i] = (long long)n;
    }
    return counts;
}

void check_identifiers_closed() {
    static const std::array<long long, 7> baseline = open_identifiers();
    if (open_identifiers() != baseline) {
        std::fprintf(stderr, "container_fuzzer: HDF5 identifiers left open (file, group, type, space, dataset, "
                             "attribute, property list):");
        for (long long n : open_identifiers()) std::fprintf(stderr, " %lld", n);
        std::fprintf(stderr, "\n");
        std::abort();
    }
}

[[noreturn]] void mismatch(const char* what, const std::string& child, const std::string& here) {
    std::fprintf(stderr, "container_fuzzer: %s\n  child: %s\n  here:  %s\n", what, child.c_str(), here.c_str());
    std::abort();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string& path = fuzz::write_scratch_file(data, size, ".h5");
    const detail::Hdf5Lock lock;
    if (in_process_only()) {
        read_in_process(path);
        check_identifiers_closed();
        return 0;
    }
    // The reader's own order: HDF5 first in a child, then here only if the child came back.
    const detail::IsolatedResult child = detail::check_container_in_child(path);
    using detail::IsolatedOutcome;
    if (child.outcome == IsolatedOutcome::library_crashed || child.outcome == IsolatedOutcome::hung)
        return 0; // HDF5's own crash or hang, which read_light_field reports as an Error: known, not ours
    // A crash of our own code in the child shows up here again, in process, with the sanitizers' full report.
    const std::string here = read_in_process(path);
    if (child.outcome == IsolatedOutcome::crashed)
        mismatch("the child crashed, this process did not", child.message, here);
    // The child runs the same checks: it must agree (read_container_info's checks fail exactly where the
    // child's do).
    if (child.outcome == IsolatedOutcome::failed && here != child.message)
        mismatch("the child and this process disagree", child.message, here);
    check_identifiers_closed();
    return 0;
}
