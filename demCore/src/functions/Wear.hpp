// Wear of mesh walls, and the surface that wear leaves (function object `wear`;
// docs/models/wear.md). Per triangle of each chosen mesh wall it books the volume worn away by
// abrasion (Archard: k F_n ds, every step of every contact) and by impact (Finnie's or Oka's
// law, once per collision, with its impact speed and angle: WearModels.hpp); the worn depth is
// that volume over the triangle's area.
//
// With `evolve`, the surface moves: every `interval` of it the depth worn since the last move,
// times `acceleration` (a liner-life study runs seconds for months), is spread from the
// triangles to their vertices - each vertex moves by the area-weighted mean of its triangles'
// worn depths along their normals, into the wall (away from the side the particles touch) -
// and the mesh, its search structures and the contact candidates are rebuilt. The run goes on
// with the worn shape; a restart carries it (the vertices and the books are saved beside each
// restart file).
//
// Outputs under postProcessing/<name>/<startTime>/: wear.dat, a line per record (time, and per
// wall the abrasion and impact volumes so far, the deepest worn depth and how far the surface
// has moved at most); per wall <wall>_NNNNNN.h5 indexed by <wall>.xdmf (the surface where it
// is, with cell fields depth, abrasionDepth, impactDepth, moved, area); with `writeStl` the worn
// surface as <wall>_<time>.stl at each record; with `profile` the section of the worn surface
// by a plane, <wall>_profile_<time>.dat (a lifter's profile over time), both in the wall's own
// frame (where it is at t = 0), so that a turning mill's lifters stay put from record to record.
#pragma once

#include "functions/FunctionObject.hpp"
#include "functions/PlaneCrossings.hpp"
#include "functions/WearModels.hpp"
#include "sim/ContactEvents.hpp"

#include <optional>
#include <vector>

namespace dem {

class MeshWall;

class WearFunction final : public FunctionObject, public ContactObserver {
  public:
    WearFunction(const std::string& name, const Dict& d);
    void start(const Simulation& sim, const std::filesystem::path& caseDir) override;
    double bytesPerRecord() const override { return recordBytes_; }
    ContactObserver* contactObserver() override { return this; }
    bool wantsPairContacts() const override { return false; }
    bool wantsCollisions() const override { return impact_ != Impact::none; }
    void contacts(const Simulation& sim, const std::vector<ContactEvent>& events) override;
    void collisionsEnded(const Simulation& sim, const std::vector<Collision>& ended) override;
    void adjust(Simulation& sim) override;
    bool hasState() const override { return true; }
    void saveState(const std::filesystem::path& file) const override;
    void loadState(const std::filesystem::path& file, Simulation& sim) override;

    /// The books of one wall (tests read them).
    struct Books {
        std::size_t wall = 0;
        const MeshWall* mesh = nullptr;
        std::vector<double> abrasion, impact; ///< m^3 per triangle, since the start
        std::vector<double> pendingVolume;    ///< m^3 per triangle, since the last move
        std::vector<double> side;             ///< sum of contact normal . face normal
        std::vector<double> moved;            ///< how far each triangle's centre moved, m
        std::vector<Vec3> original;           ///< the vertices at the start of the study
        std::vector<Vec3> vertices;           ///< now
    };
    const std::vector<Books>& books() const { return books_; }

  protected:
    void execute(const Simulation& sim) override;

  private:
    enum class Impact { none, finnie, oka };
    Books* booksOf(int wall);
    void move(Simulation& sim, Books& b);
    void writeRecord(const Simulation& sim, Books& b);

    std::vector<std::string> wallNames_;
    double archard_ = 0.0; ///< m^3/(N m)
    Impact impact_ = Impact::none;
    double finnie_ = 0.0; ///< m^3/J
    OkaWear oka_;
    bool evolve_ = false;
    double moveInterval_ = 0.0, acceleration_ = 1.0;
    double timeStart_ = 0.0; ///< nothing is booked before (a charge settling into a mill)
    bool writeStl_ = false;
    std::optional<SamplingPlane> profile_;

    std::vector<Books> books_;
    std::vector<int> booksIndex_; ///< by wall index: into books_, or -1
    double lastMove_ = 0.0;
    std::filesystem::path dir_;
    std::ofstream series_;
    struct Record {
        std::string file;
        double time;
    };
    std::vector<std::vector<Record>> records_; ///< per books_ entry
    double recordBytes_ = 0.0; ///< of each record file: every wall's points, triangles, fields
};

} // namespace dem
