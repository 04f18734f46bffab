// What the contact loops count and keep of a step: the statistics of all contacts (counts,
// overlaps, stored spring energy, the narrow phase's work), and one record per contact for the
// energy books and the contact events (sim/ContactEvents.hpp). Each thread fills its own
// ContactCounter; the driver adds them in thread order.
#pragma once

#include "contact/ContactGeometry.hpp"
#include "contact/ShapeContact.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace dem {

/// Contact statistics of one step (particle-particle and particle-wall).
struct ContactStats {
    std::size_t contacts = 0; ///< particle-particle and particle-wall
    std::size_t wallContacts = 0;
    double meanOverlap = 0.0; ///< mean of overlap / smaller (volume-equivalent) diameter
    double maxOverlap = 0.0;
    double elasticEnergy = 0.0; ///< stored in all springs
    // narrow phase of pairs with a non-spherical particle (bounding spheres overlapping)
    std::size_t shapePairs = 0;       ///< pairs examined
    std::size_t shapeSkipped = 0;     ///< pairs known to be still apart, not examined
    std::size_t shapeEvaluations = 0; ///< support-function evaluations they took
    std::size_t shapeFallbacks = 0;   ///< pairs where Newton stalled and the fallback ran
    std::size_t shapeUnresolved = 0;  ///< pairs where neither converged

    /// Adds another thread's counts (the overlap mean is summed; divide once at the end).
    void add(const ContactStats& c) {
        contacts += c.contacts;
        wallContacts += c.wallContacts;
        meanOverlap += c.meanOverlap;
        maxOverlap = std::max(maxOverlap, c.maxOverlap);
        elasticEnergy += c.elasticEnergy;
        shapePairs += c.shapePairs;
        shapeSkipped += c.shapeSkipped;
        shapeEvaluations += c.shapeEvaluations;
        shapeFallbacks += c.shapeFallbacks;
        shapeUnresolved += c.shapeUnresolved;
    }
};

/// One contact of the step as the energy books need it: its bodies, arms and dissipative force
/// parts. Kept only while something reads them (energy books or a contact observer).
struct ContactRecord {
    std::uint32_t i;
    std::int32_t j;  ///< particle index, or -1 - wall index for a wall
    Vec3 armI, armJ; ///< centre to contact point
    Vec3 force;      ///< total on i
    Vec3 normalDamping, tangentialDamping, friction, rollingTorque;
};

/// What the contact events need of a contact beyond its record: kept beside the records only
/// while a contact observer watches (ContactCounter::keepGeometry), so that the energy books
/// alone move no more memory than they need.
struct ContactRecordGeometry {
    Vec3 normal;        ///< unit, from j (or the wall) into i
    double overlap;     ///< m
    double slip;        ///< spring energy released by sliding, J
    std::int32_t facet; ///< a wall's element or triangle the loads are booked on; -1 for pairs
};

/// One thread's statistics and energy records of the step.
struct ContactCounter {
    ContactStats stats;
    double slip = 0.0; ///< spring energy released while sliding, J
    std::vector<ContactRecord> records;
    /// beside records[k] while keepGeometry is set (contact events), else empty
    std::vector<ContactRecordGeometry> geometry;
    bool keepGeometry = false;

    void clear() {
        stats = ContactStats{};
        slip = 0.0;
        records.clear();
        geometry.clear();
    }
    /// One contact: its overlap over the smaller diameter and the energy in its springs.
    void count(double overlapFrac, double elasticEnergy) {
        ++stats.contacts;
        stats.meanOverlap += overlapFrac;
        stats.maxOverlap = std::max(stats.maxOverlap, overlapFrac);
        stats.elasticEnergy += elasticEnergy;
    }
    void count(double overlapFrac, const ContactForce& f) { count(overlapFrac, f.elasticEnergy); }
    /// Keeps the record of a contact (normal n, overlap, and the wall facet or -1).
    void book(const ContactForce& f, const ContactRecord& r, const Vec3& n, double overlap,
              std::int32_t facet) {
        slip += f.slipDissipation;
        records.push_back(r);
        if (keepGeometry) geometry.push_back({n, overlap, f.slipDissipation, facet});
    }
    void countShape(const ShapeContact& c) {
        ++stats.shapePairs;
        stats.shapeEvaluations += static_cast<std::size_t>(c.iterations);
        stats.shapeFallbacks += c.fellBack;
        stats.shapeUnresolved += c.unresolved;
    }
};

} // namespace dem
