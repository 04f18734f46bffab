// The wall counterpart of the neighbour list: the (particle, wall) pairs that may touch before
// the next neighbour rebuild, each with the contact history of its touches.
//
// Built with the neighbour list from the same reference positions: a wall is a candidate of a
// particle when the gap between them is below the skin, so no contact can start unseen while no
// particle has moved half a skin. Most particles are far from every wall and cost nothing here,
// in memory or time. Walls whose shape moves (a plane tilting about a point) are searched afresh
// every step. History is carried across rebuilds and restarts by particle id, wall and element.
#pragma once

#include "contact/ContactGeometry.hpp"
#include "particles/ParticleStore.hpp"
#include "walls/Wall.hpp"

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace dem {

/// History of one touch of a candidate: which element (face, triangle) and its spring.
struct WallTouchHistory {
    std::int32_t element = -1; ///< -1: free
    ContactHistory history;
    Vec3 normal = Vec3::Zero(); ///< last normal (walls whose history follows the surface)
};

/// A particle that may touch a wall, and what it carries of its touches with it.
struct WallCandidate {
    ParticleId id = 0;          ///< the particle's id: history outlives re-ordering
    std::uint32_t particle = 0; ///< its index now
    std::int32_t wall = 0;
    std::array<WallTouchHistory, Wall::kMaxTouches> touch; ///< at most kMaxTouches per wall
    /// The wall's elements its touches can come from until the next build
    /// (Wall::candidateElements): WallContactList::elements()[firstElement ..
    /// firstElement + nElements); nElements -1: the wall keeps no list (touchesOf).
    std::uint32_t firstElement = 0;
    std::int32_t nElements = -1;
    Vec3 seenAt = Vec3::Zero(); ///< where the list was found (the wall's frame)
};

/// A wall contact's history by id, for restarts.
struct SavedWallContact {
    ParticleId particle;
    std::int32_t wall, element;
    ContactHistory history;
    Vec3 normal = Vec3::Zero();
};

class WallContactList {
  public:
    using Walls = std::vector<std::unique_ptr<Wall>>;

    /// Finds the candidates at the current positions (call with every neighbour rebuild): gap
    /// below `skin`. Keeps the history of touches that carried state, by id. Parallel over the
    /// particles on nThreads; the list is the same for any number of threads.
    void build(const ParticleStore& p, const Walls& walls, double skin, int nThreads = 1);
    /// Re-finds the candidates of walls whose shape moves (each step, before the contacts; the
    /// particle order must not have changed since build). Cheap no-op when no wall moves.
    void refreshMoving(const ParticleStore& p, const Walls& walls);

    /// Candidates grouped by particle: rows()[r] .. rows()[r + 1] share one particle, in the
    /// particle order and wall order; threads split the rows.
    const std::vector<std::uint32_t>& rows() const { return rowStart_; }
    std::vector<WallCandidate>& candidates() { return cand_; }
    const std::vector<WallCandidate>& candidates() const { return cand_; }
    /// The element lists of the candidates (WallCandidate::firstElement).
    const std::vector<NearElement>& elements() const { return elements_; }

    /// Touches that carry state, by particle id (restarts, and across rebuilds).
    std::vector<SavedWallContact> saveContacts() const;
    /// Puts saved histories onto the current candidates (after build).
    void restoreContacts(std::vector<SavedWallContact> saved);

  private:
    /// Forms the candidate set afresh in (particle, wall) order, with the element lists.
    void searchAll(const ParticleStore& p, const Walls& walls, int nThreads);
    /// Re-forms it for walls whose shape moves: the candidates of walls with a fixed shape stay
    /// as they are, moving walls are searched with margin 0 and keep the history of the same
    /// (particle, wall).
    void searchMoving(const ParticleStore& p, const Walls& walls);
    void indexRows();

    std::vector<WallCandidate> cand_, scratch_;
    std::vector<NearElement> elements_;
    std::vector<std::uint32_t> rowStart_;
    double skin_ = 0.0;
    bool anyMoving_ = false;
};

} // namespace dem
