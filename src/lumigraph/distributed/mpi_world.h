// SPDX-License-Identifier: MIT
// The MPI job this process belongs to: initialisation, its rank, and the agreement step that turns one rank's failure
// into the same error on every rank (no rank left waiting in a collective).
#pragma once

#include "lumigraph/core/error.h"

#include <memory>
#include <optional>
#include <string>

namespace lumigraph {

/// Thrown on every rank by MpiWorld::agree when some rank failed: "rank R: cause" of the lowest failing rank.
class AgreedError : public Error {
  public:
    using Error::Error;
};

/// MPI_COMM_WORLD, initialised for the lifetime of the object (one per process; MPI cannot be initialised twice).
/// Agreement and the other steps here run on MPI_COMM_WORLD from the thread that made the world; frames are
/// composited on a duplicate of it (mpi_communicators.h), from a compositing thread where MPI allows it, so the two
/// never see each other's collectives.
class MpiWorld {
  public:
    MpiWorld();
    ~MpiWorld();
    MpiWorld(const MpiWorld&) = delete;
    MpiWorld& operator=(const MpiWorld&) = delete;

    int rank() const { return m_rank; }
    int size() const { return m_size; }
    /// Whether MPI gave MPI_THREAD_MULTIPLE: a second thread may composite while this one renders and agrees.
    bool compositing_thread_allowed() const { return m_thread_multiple; }

    /// Collective: returns if no rank passes an error; otherwise throws AgreedError on every rank, naming the lowest
    /// failing rank and its error.
    void agree(const std::optional<std::string>& error) const;
    /// Runs `body` on every rank and agrees on whether it threw (its lumigraph::Error or std::exception message).
    template <class Body> void agree_on(Body&& body) const {
        std::optional<std::string> error;
        try {
            body();
        } catch (const std::exception& e) {
            error = e.what();
        }
        agree(error);
    }

    /// Collective: `text` as rank `root` has it, on every rank.
    void broadcast(std::string& text, int root) const;
    /// Collective: the largest `value` of any rank, on rank 0 (elsewhere: `value`).
    double max_on_root(double value) const;
    /// Collective: returns once every rank has called it.
    void barrier() const;

    /// Ends every rank of the job at once (a failure the others cannot learn of through agree()).
    [[noreturn]] void abort(int code) const;

    struct Communicators;
    const Communicators& communicators() const { return *m_communicators; }

  private:
    int m_rank = 0, m_size = 1;
    bool m_thread_multiple = false;
    std::unique_ptr<Communicators> m_communicators;
};

} // namespace lumigraph
