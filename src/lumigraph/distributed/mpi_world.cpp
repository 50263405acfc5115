// SPDX-License-Identifier: MIT
// MPI initialisation and the agreement step.
#include "lumigraph/distributed/mpi_world.h"

#include "lumigraph/distributed/mpi_communicators.h"

#include <mpi.h>

#include <cstdlib>
#include <malloc.h>
#include <vector>

namespace lumigraph {

MpiWorld::MpiWorld() {
    int initialized = 0;
    MPI_Initialized(&initialized);
    if (initialized) fail("MPI is already initialised in this process");
    // The thread that made the world calls MPI, and a compositing thread on its own communicator where MPI gives
    // MPI_THREAD_MULTIPLE (otherwise frames are composited on this thread, one after the other).
    int provided = 0;
    if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_MULTIPLE, &provided) != MPI_SUCCESS)
        fail("--distributed: MPI_Init failed (run under mpirun)");
    m_thread_multiple = provided >= MPI_THREAD_MULTIPLE;
    // A frame's buffers (sums, bands, resolved images: megabytes each) come from the heap and stay there for the next
    // frame. glibc's default maps and unmaps each such block per frame, which in a rank (MPI's threads beside ours)
    // made 1024^2 rt frames 6x slower: 10.4 against 61.6 frames/s on 2 ranks, compositing alone 123 ms against 3.2.
#ifdef __GLIBC__
    // Process-wide, like MPI_Init itself; where glibc refuses a value its default stays, which is only slower.
    mallopt(M_MMAP_THRESHOLD, 32 << 20); // the most mallopt(3) documents: a 1024^2 frame's sums from the heap
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
#endif
    // Errors in collectives return codes instead of aborting; agree() and abort() decide what happens.
    MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
    MPI_Comm_rank(MPI_COMM_WORLD, &m_rank);
    MPI_Comm_size(MPI_COMM_WORLD, &m_size);
    m_communicators = std::make_unique<Communicators>();
    if (MPI_Comm_dup(MPI_COMM_WORLD, &m_communicators->compositing) != MPI_SUCCESS) abort(1);
    MPI_Comm_set_errhandler(m_communicators->compositing, MPI_ERRORS_RETURN);
}

MpiWorld::~MpiWorld() {
    if (m_communicators && m_communicators->compositing != MPI_COMM_NULL) MPI_Comm_free(&m_communicators->compositing);
    MPI_Finalize();
}

void MpiWorld::agree(const std::optional<std::string>& error) const {
    const int mine = error ? m_rank : m_size;
    int failing = m_size;
    if (MPI_Allreduce(&mine, &failing, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD) != MPI_SUCCESS) abort(1);
    if (failing == m_size) return;
    std::string text = m_rank == failing ? *error : std::string();
    broadcast(text, failing);
    throw AgreedError(fmt::format("rank {}: {}", failing, text));
}

void MpiWorld::broadcast(std::string& text, int root) const {
    int length = m_rank == root ? int(text.size()) : 0;
    if (MPI_Bcast(&length, 1, MPI_INT, root, MPI_COMM_WORLD) != MPI_SUCCESS) abort(1);
    text.resize(std::size_t(length));
    if (MPI_Bcast(text.data(), length, MPI_CHAR, root, MPI_COMM_WORLD) != MPI_SUCCESS) abort(1);
}

double MpiWorld::max_on_root(double value) const {
    double most = value;
    if (MPI_Reduce(&value, &most, 1, MPI_DOUBLE, MPI_MAX, 0, MPI_COMM_WORLD) != MPI_SUCCESS) abort(1);
    return m_rank == 0 ? most : value;
}

void MpiWorld::barrier() const {
    if (MPI_Barrier(MPI_COMM_WORLD) != MPI_SUCCESS) abort(1);
}

void MpiWorld::abort(int code) const {
    MPI_Abort(MPI_COMM_WORLD, code);
    std::_Exit(code); // MPI_Abort does not return; this keeps the compiler's promise if it did
}

} // namespace lumigraph
