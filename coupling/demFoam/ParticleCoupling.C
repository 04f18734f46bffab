#include "ParticleCoupling.H"

#include "fluid/FluidCoupling.hpp"
#include "sim/Simulation.hpp"

#include "fvm.H"
#include "zeroGradientFvPatchFields.H"

#include <algorithm>
#include <omp.h>
#include <stdexcept>
#include <unordered_map>

namespace demfoam {

using namespace Foam;

namespace {
vector toFoam(const dem::Vec3& v) {
    return vector(v.x(), v.y(), v.z());
}
dem::Vec3 toDem(const vector& v) {
    return dem::Vec3(v.x(), v.y(), v.z());
}
} // namespace

ParticleCoupling::ParticleCoupling(const fvMesh& mesh, const dictionary& dict, dem::Simulation& sim,
                                   scalar rho, const vector& g)
    : mesh_(mesh), sim_(sim), rho_(rho), g_(g), solid_(mesh.nCells(), 0.0),
      KslV_(mesh.nCells(), 0.0), KvV_(mesh.nCells(), Zero) {
    const word dragName = dict.get<word>("drag");
    try {
        drag_ = makeDragLaw(dragName);
    } catch (const std::invalid_argument& e) {
        FatalIOErrorInFunction(dict) << "drag: " << e.what() << exit(FatalIOError);
    }
    model_ = dict.getOrDefault<word>("voidFraction", "divided");
    if (model_ != "centre" && model_ != "divided" && model_ != "smoothed")
        FatalIOErrorInFunction(dict)
            << "voidFraction: expected one of centre, divided, smoothed; got '" << model_ << "'"
            << exit(FatalIOError);
    samples_ = dict.getOrDefault<label>("samplesPerDiameter", 3);
    if (samples_ < 1)
        FatalIOErrorInFunction(dict)
            << "samplesPerDiameter: expected >= 1, got " << samples_ << exit(FatalIOError);
    if (model_ == "smoothed") {
        smoothingLength_ = dict.get<scalar>("smoothingLength");
        if (!(smoothingLength_ > 0))
            FatalIOErrorInFunction(dict) << "smoothingLength: expected > 0 (m), got "
                                         << smoothingLength_ << exit(FatalIOError);
    }
    alphaMin_ = dict.getOrDefault<scalar>("alphaMin", 0.3);
    if (!(alphaMin_ > 0 && alphaMin_ < 1))
        FatalIOErrorInFunction(dict)
            << "alphaMin: expected 0 < alphaMin < 1, got " << alphaMin_ << exit(FatalIOError);
    pressureForce_ = dict.getOrDefault<bool>("pressureGradientForce", true);
    viscousForce_ = dict.getOrDefault<bool>("viscousForce", false);
    interval_ = dict.getOrDefault<label>("couplingInterval", 1);
    if (interval_ < 1)
        FatalIOErrorInFunction(dict) << "couplingInterval: expected >= 1 fluid steps, got "
                                     << interval_ << exit(FatalIOError);
    cacheCells();
    const word modelType = dict.getOrDefault<word>("modelType", "A");
    if (modelType != "A")
        FatalIOErrorInFunction(dict) << "modelType: only A (Zhou et al. 2010 set II: -eps grad p "
                                        "in the fluid, pressure gradient force on the particles) "
                                        "is implemented; got '"
                                     << modelType << "'" << exit(FatalIOError);
}

void ParticleCoupling::map(const volVectorField& U, const volScalarField& nu) {
    const dem::ParticleStore& p = sim_.particles;
    const std::size_t n = p.nOwned();
    const bool centreOnly = model_ == "centre";
    start_.assign(n + 1, 0);
    shares_.clear();
    K_.assign(n, 0.0);
    volume_.assign(n, 0.0);
    v_.assign(n, dem::Vec3::Zero());

    // 1. the cells each particle's volume lies in, as this rank sees them
    // The sample points: each thread those of its own range of particles into a buffer of its
    // own, then copied into one list in particle order. The buffers are kept from map to map:
    // fresh ones of this size cost page faults every time.
    std::vector<dem::Vec3>& pts = pts_;
    std::vector<std::size_t>& firstPoint = firstPoint_;
    List<scalar> found(n, 0.0);
    firstPoint.assign(n + 1, 0);
    const int nThreads = omp_get_max_threads();
    threadPoints_.resize(static_cast<std::size_t>(nThreads));
    threadShares_.resize(static_cast<std::size_t>(nThreads));
#pragma omp parallel num_threads(nThreads)
    {
        const std::size_t nt = static_cast<std::size_t>(omp_get_num_threads());
        const std::size_t t = static_cast<std::size_t>(omp_get_thread_num());
        const std::size_t begin = n * t / nt, end = n * (t + 1) / nt;
        // moved out while in use: the buffers' headers side by side in threadPoints_ would
        // share a cache line between the threads at every push_back
        std::vector<dem::Vec3> mine = std::move(threadPoints_[t]);
        mine.clear();
        for (std::size_t i = begin; i < end; ++i) {
            volume_[i] = dem::particleVolume(p, i);
            v_[i] = p.v[i];
            const std::size_t before = mine.size();
            if (centreOnly)
                mine.push_back(p.x[i]);
            else
                dem::volumeSamplePoints(p, i, samples_, mine);
            firstPoint[i + 1] = mine.size() - before; // a count until the prefix sum
        }
#pragma omp barrier
#pragma omp single
        {
            for (std::size_t i = 0; i < n; ++i)
                firstPoint[i + 1] += firstPoint[i];
            pts.resize(firstPoint[n]);
        }
        std::copy(mine.begin(), mine.end(),
                  pts.begin() + static_cast<std::ptrdiff_t>(firstPoint[begin]));
        threadPoints_[t] = std::move(mine);
    }
    std::vector<label>& cellOfPoint = cellOfPoint_;
    cellOfPoint.resize(pts.size());
    // Most points lie in the cell of their particle's centre, or next to it, and most centres
    // in the cell they were in at the last map: that is searched first, on all threads; what
    // it misses goes to OpenFOAM's search of the whole mesh afterwards, on one thread (its
    // search tree is built on first use). The last map's centre cells are kept by index with
    // the ids they were for: the DEM re-orders its store rarely (every sortInterval steps), so
    // they are almost always still in place; where not, they are found by id.
    const std::size_t kept = std::min(n, hintId_.size());
    bool reordered = hintId_.size() > n;
    for (std::size_t i = 0; i < kept && !reordered; ++i)
        reordered = hintId_[i] != p.id[i];
    std::unordered_map<dem::ParticleId, label> byId;
    if (reordered) {
        byId.reserve(hintId_.size());
        for (std::size_t i = 0; i < hintId_.size(); ++i)
            byId.emplace(hintId_[i], hintCell_[i]);
    }
    auto lastCell = [&](std::size_t i) -> label {
        if (!reordered) return i < kept ? hintCell_[i] : -1;
        const auto it = byId.find(p.id[i]); // a read: the map is not changed meanwhile
        return it == byId.end() ? -1 : it->second;
    };
    std::vector<label>& centreCell = centreCell_;
    centreCell.assign(n, kUnknown);
#pragma omp parallel for schedule(static) num_threads(nThreads)
    for (std::size_t i = 0; i < n; ++i) {
        const label hint = lastCell(i);
        if (hint < 0) continue;
        const label c0 = nearCell(toFoam(p.x[i]), hint);
        centreCell[i] = c0;
        if (c0 < 0) continue;
        // a point can only be beyond those faces of c0 that are closer to the centre than the
        // farthest point (with a margin far above round-off): the others need no test
        const unsigned close = facesWithin(c0, toFoam(p.x[i]), spread(pts, firstPoint, i, p.x[i]));
        for (std::size_t k = firstPoint[i]; k < firstPoint[i + 1]; ++k) {
            const point x = toFoam(pts[k]);
            cellOfPoint[k] = centreOnly || !beyondAny(x, c0, close) ? c0 : nearCell(x, c0);
        }
    }
    label previous = -1; // the last centre found: the store is in spatial order
    for (std::size_t i = 0; i < n; ++i) {
        if (centreCell[i] == kUnknown) {
            const label own = lastCell(i);
            centreCell[i] = locate(toFoam(p.x[i]), own >= 0 ? own : previous);
            for (std::size_t k = firstPoint[i]; k < firstPoint[i + 1]; ++k)
                cellOfPoint[k] = kUnknown;
        }
        if (centreCell[i] >= 0) previous = centreCell[i];
        for (std::size_t k = firstPoint[i]; k < firstPoint[i + 1]; ++k) {
            if (cellOfPoint[k] == kUnknown)
                cellOfPoint[k] = centreOnly ? centreCell[i] : locate(toFoam(pts[k]), centreCell[i]);
            if (cellOfPoint[k] >= 0) found[i] += 1.0;
        }
    }
    // -1 where a centre has left this rank's cells: searched afresh next time
    hintId_.assign(p.id.begin(), p.id.begin() + static_cast<std::ptrdiff_t>(n));
    hintCell_ = centreCell;
    // a particle's points may lie on several ranks: weights are shares of all found points
    Pstream::listCombineGather(found, plusEqOp<scalar>());
    Pstream::listCombineScatter(found);

    // 2. weights: each thread's particles in a list of their own, joined in particle order
    solid_ = 0.0;
    mapped_ = 0, lost_ = 0;
    particleVolume_ = 0;
    for (std::vector<Share>& b : threadShares_)
        b.clear(); // joined below whether or not its thread ran
#pragma omp parallel num_threads(nThreads)
    {
        const std::size_t t = static_cast<std::size_t>(omp_get_thread_num());
        std::vector<Share> mine = std::move(threadShares_[t]); // as threadPoints_ above
        mine.clear();
#pragma omp for schedule(static) nowait
        for (std::size_t i = 0; i < n; ++i) {
            // start_ holds the share count of each particle until the join
            const std::size_t first = mine.size();
            if (found[i] == 0) continue;
            const scalar w = 1.0 / found[i];
            // a sub-point stands for a small cube of the particle, of side h (the lattice
            // spacing): the part of that cube beyond a face of its cell goes to the cell
            // across, so the mapped volume moves continuously as a particle crosses a face
            // instead of jumping
            const double h = centreOnly ? 0.0 : samplePitch(p, i);
            // the faces of the centre's cell that no sub-cube in that cell can reach (the
            // centre farther from them than its farthest point and half a cube, with a margin
            // far above round-off): skipped, which gives the same shares as testing them
            const label c0 = centreCell[i];
            const unsigned reach =
                h > 0 && c0 >= 0
                    ? facesWithin(c0, toFoam(p.x[i]), spread(pts, firstPoint, i, p.x[i]) + 0.5 * h)
                    : ~0u;
            for (std::size_t k = firstPoint[i]; k < firstPoint[i + 1]; ++k) {
                const label c = cellOfPoint[k];
                if (c < 0) continue;
                scalar own = w;
                if (h > 0) {
                    const point x = toFoam(pts[k]);
                    const unsigned mask = c == c0 ? reach : ~0u;
                    for (label f = planeStart_[c]; f < planeStart_[c + 1]; ++f) {
                        const FacePlane& face = planes_[f];
                        // a boundary face (wall, or another rank's cells): the cube stays here
                        if (face.other < 0) continue;
                        const label slot = f - planeStart_[c];
                        if (slot < 32 && !((mask >> slot) & 1u)) continue;
                        const scalar inside = (face.centre - x) & face.normal; // >= 0
                        if (inside >= 0.5 * h) continue;
                        const scalar beyond = w * min(0.5, max(0.0, 0.5 - inside / h));
                        if (beyond <= 0) continue;
                        addShare(mine, first, face.other, beyond);
                        own -= beyond;
                    }
                }
                addShare(mine, first, c, own);
            }
            start_[i + 1] = static_cast<label>(mine.size() - first);
        }
        threadShares_[t] = std::move(mine);
    }
    for (std::size_t i = 0; i < n; ++i)
        start_[i + 1] += start_[i];
    shares_.reserve(static_cast<std::size_t>(start_[n]));
    for (const std::vector<Share>& t : threadShares_)
        shares_.insert(shares_.end(), t.begin(), t.end());
    inMesh_.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
        particleVolume_ += volume_[i];
        for (label s = start_[i]; s < start_[i + 1]; ++s)
            solid_[shares_[s].cell] += shares_[s].weight * volume_[i];
        inMesh_[i] = found[i] > 0;
        if (inMesh_[i])
            ++mapped_;
        else
            ++lost_;
    }

    // the void fraction the drag sees: after smoothing and the lower bound
    scalarField eps(mesh_.nCells());
    {
        scalarField s(solid_ / mesh_.V().field());
        if (model_ == "smoothed") smooth(s);
        eps = max(1.0 - s, alphaMin_);
    }
    // the fluid state at each particle (summed over ranks)
    List<scalar> epsAt(n, 0.0), nuAt(n, 0.0);
    List<vector> UAt(n, Zero);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
        for (label s = start_[i]; s < start_[i + 1]; ++s) {
            const Share& sh = shares_[s];
            epsAt[i] += sh.weight * eps[sh.cell];
            UAt[i] += sh.weight * U[sh.cell];
            nuAt[i] += sh.weight * nu[sh.cell];
        }
    Pstream::listCombineGather(epsAt, plusEqOp<scalar>());
    Pstream::listCombineScatter(epsAt);
    Pstream::listCombineGather(UAt, plusEqOp<vector>());
    Pstream::listCombineScatter(UAt);
    Pstream::listCombineGather(nuAt, plusEqOp<scalar>());
    Pstream::listCombineScatter(nuAt);

    // 3. each particle's exchange coefficient, the same on every rank
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
        if (found[i] == 0) continue;
        DragInput in;
        in.voidFraction = epsAt[i];
        in.diameter = 2.0 * p.equivalentRadius(i);
        in.slip = mag(UAt[i] - toFoam(v_[i]));
        in.rho = rho_;
        in.mu = rho_ * nuAt[i];
        K_[i] = drag_->coefficient(in);
    }
    KslV_ = 0.0;
    KvV_ = Zero;
    shortestRelaxation_ = GREAT;
    for (std::size_t i = 0; i < n; ++i) {
        if (K_[i] > 0) shortestRelaxation_ = std::min(shortestRelaxation_, p.mass[i] / K_[i]);
        for (label s = start_[i]; s < start_[i + 1]; ++s) {
            const Share& sh = shares_[s];
            KslV_[sh.cell] += sh.weight * K_[i];
            KvV_[sh.cell] += sh.weight * K_[i] * toFoam(v_[i]);
        }
    }
}

void ParticleCoupling::checkRelaxation(scalar interval) {
    // the drag is held over the interval: a particle that would reach the fluid's speed sooner
    // overshoots it (forward Euler on m dv/dt = K (u - v): unstable beyond twice m/K)
    if (interval <= shortestRelaxation_ || warnedRelaxation_) return;
    warnedRelaxation_ = true;
    WarningInFunction << "a particle's drag relaxation time m/K = " << shortestRelaxation_
                      << " s is shorter than the coupling interval " << interval
                      << " s (deltaT x couplingInterval): its drag, held over the interval, "
                      << (interval > 2 * shortestRelaxation_ ? "is unstable" : "overshoots")
                      << "; lower deltaT or couplingInterval (said once)" << endl;
}

void ParticleCoupling::addShare(std::vector<Share>& shares, std::size_t first, label cell,
                                scalar w) {
    // a particle has few cells: a linear search of its own shares keeps one per cell
    for (std::size_t s = first; s < shares.size(); ++s)
        if (shares[s].cell == cell) {
            shares[s].weight += w;
            return;
        }
    shares.push_back({cell, w});
}

double ParticleCoupling::samplePitch(const dem::ParticleStore& p, std::size_t i) const {
    const double half =
        p.isSphere(i) ? p.radius[i]
                      : p.shapes[static_cast<std::size_t>(p.shape[i])].geometry.halfAxes.maxCoeff();
    return 2.0 * half / double(samples_);
}

void ParticleCoupling::cacheCells() {
    const cellList& cells = mesh_.cells();
    const labelList& owner = mesh_.faceOwner();
    const labelList& neighbour = mesh_.faceNeighbour();
    const vectorField& Sf = mesh_.faceAreas();
    const vectorField& Cf = mesh_.faceCentres();
    const label nInternal = mesh_.nInternalFaces();
    planeStart_.assign(1, 0);
    planes_.clear();
    nearStart_.assign(1, 0);
    near_.clear();
    bounds_ = boundBox(mesh_.points(), false); // this rank's points only
    bounds_.inflate(1e-9);
    std::vector<label> seen(cells.size(), -1);
    forAll(cells, c) {
        for (const label f : cells[c]) {
            const bool mine = owner[f] == c;
            const label other = f < nInternal ? (mine ? neighbour[f] : owner[f]) : -1;
            // the normal as the spill of the divided model had it from the mesh
            planes_.push_back({Cf[f], mine ? Sf[f] : vector(-Sf[f]),
                               (mine ? 1.0 : -1.0) * Sf[f] / mag(Sf[f]), other});
        }
        planeStart_.push_back(static_cast<label>(planes_.size()));
        // every cell touching c (a point within a grain of c's centre is in c or in one of
        // them): across faces first, then across edges and corners
        seen[c] = c;
        for (const label n : mesh_.cellCells()[c])
            if (seen[n] != c) seen[n] = c, near_.push_back(n);
        for (const label pt : mesh_.cellPoints()[c])
            for (const label n : mesh_.pointCells()[pt])
                if (seen[n] != c) seen[n] = c, near_.push_back(n);
        nearStart_.push_back(static_cast<label>(near_.size()));
    }
}

double ParticleCoupling::spread(const std::vector<dem::Vec3>& pts,
                                const std::vector<std::size_t>& first, std::size_t i,
                                const dem::Vec3& centre) {
    double r2 = 0.0;
    for (std::size_t k = first[i]; k < first[i + 1]; ++k)
        r2 = std::max(r2, (pts[k] - centre).squaredNorm());
    return std::sqrt(r2);
}

unsigned ParticleCoupling::facesWithin(label c, const point& x, scalar r) const {
    const label nFaces = planeStart_[c + 1] - planeStart_[c];
    if (nFaces > 32) return ~0u;
    const scalar reach = r * (1 + 1e-6) + 1e-9 * r;
    unsigned mask = 0;
    for (label f = 0; f < nFaces; ++f) {
        const FacePlane& face = planes_[planeStart_[c] + f];
        if (((face.centre - x) & face.normal) < reach) mask |= 1u << f;
    }
    return mask;
}

bool ParticleCoupling::beyondAny(const point& x, label c, unsigned faces) const {
    const label nFaces = planeStart_[c + 1] - planeStart_[c];
    for (label f = 0; f < nFaces; ++f) {
        if (f < 32 && !((faces >> f) & 1u)) continue;
        const FacePlane& face = planes_[planeStart_[c] + f];
        if ((face.area & (x - face.centre)) > 0) return true;
    }
    return false;
}

label ParticleCoupling::faceBeyond(const point& x, label c) const {
    for (label f = planeStart_[c]; f < planeStart_[c + 1]; ++f)
        if ((planes_[f].area & (x - planes_[f].centre)) > 0) return f;
    return -1;
}

bool ParticleCoupling::inCell(const point& x, label c) const {
    return faceBeyond(x, c) < 0;
}

label ParticleCoupling::nearCell(const point& x, label hint) const {
    // face planes: exact for the convex cells of block and hex-dominant meshes, and a tenth
    // of the cost of the tet decomposition. First a walk: across the first face x is beyond,
    // a few times (a point next to its hint is found in one to three steps), then every cell
    // around the hint.
    label c = hint;
    for (int hop = 0; hop < 4 && c >= 0; ++hop) {
        const label out = faceBeyond(x, c);
        if (out < 0) return c;
        c = planes_[out].other;
    }
    for (label k = nearStart_[hint]; k < nearStart_[hint + 1]; ++k)
        if (inCell(x, near_[k])) return near_[k];
    return kUnknown;
}

label ParticleCoupling::locate(const point& x, label hint) const {
    if (hint >= 0) {
        const label c = nearCell(x, hint);
        if (c != kUnknown) return c;
    }
    // outside this rank's cells' box: in none of them (in a parallel run, the grains in the
    // other ranks' parts would otherwise each take a search of the whole mesh at every map)
    if (!bounds_.contains(x)) return -1;
    return mesh_.findCell(x);
}

void ParticleCoupling::smooth(scalarField& solid) const {
    // one implicit diffusion step, (1 - L^2 lap) s' = s with zero-gradient walls: conserves the
    // total solid volume and spreads a particle larger than its cell over a length L
    volScalarField s(IOobject("solidFractionSmoothing", mesh_.time().timeName(), mesh_,
                              IOobject::NO_READ, IOobject::NO_WRITE, false),
                     mesh_, dimensionedScalar("zero", dimless, 0.0),
                     zeroGradientFvPatchScalarField::typeName);
    s.primitiveFieldRef() = solid;
    s.correctBoundaryConditions();
    const dimensionedScalar L2("L2", dimArea, smoothingLength_ * smoothingLength_);
    fvScalarMatrix eqn(fvm::Sp(dimensionedScalar("one", dimless, 1.0), s) - fvm::laplacian(L2, s));
    eqn.source() += solid * mesh_.V().field();
    eqn.solve(mesh_.solverDict("voidFractionSmoothing"));
    solid = s.primitiveField();
}

void ParticleCoupling::setFields(volScalarField& voidfraction, volScalarField& Ksl,
                                 volVectorField& Us) const {
    scalarField s(solid_ / mesh_.V().field());
    if (model_ == "smoothed") smooth(s);
    voidfraction.primitiveFieldRef() = max(1.0 - s, alphaMin_);
    voidfraction.correctBoundaryConditions();
    Ksl.primitiveFieldRef() = KslV_ / mesh_.V().field();
    Ksl.correctBoundaryConditions();
    forAll(Us, c) Us[c] = KslV_[c] > 0 ? vector(KvV_[c] / KslV_[c]) : vector(Zero);
    Us.correctBoundaryConditions();
}

void ParticleCoupling::giveLoads(const volVectorField& U, const volScalarField& p,
                                 const volScalarField& nuEff) {
    dem::ParticleStore& ps = sim_.particles;
    const std::size_t n = ps.nOwned();
    if (n != K_.size())
        FatalErrorInFunction << "the DEM has " << label(n) << " particles, the last map "
                             << label(K_.size()) << ": map before every exchange"
                             << exit(FatalError);
    // the pressure gradient from the face gradients, as the fluid's momentum takes it
    const volVectorField gradP(fvc::reconstruct(fvc::snGrad(p) * mesh_.magSf()));
    tmp<volVectorField> viscousTmp;
    if (viscousForce_) viscousTmp = fvc::laplacian(nuEff, U);
    const volVectorField* viscous = viscousForce_ ? &viscousTmp() : nullptr;
    // the drag (kept apart for the conservation check) and the other fluid forces, per share
    List<vector> drag(n, Zero), force(n, Zero);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
        for (label s = start_[i]; s < start_[i + 1]; ++s) {
            const Share& sh = shares_[s];
            drag[i] += sh.weight * K_[i] * (U[sh.cell] - toFoam(v_[i]));
            if (pressureForce_) force[i] -= sh.weight * rho_ * volume_[i] * gradP[sh.cell];
            if (viscous) force[i] += sh.weight * rho_ * volume_[i] * (*viscous)[sh.cell];
        }
    }
    for (List<vector>* l : {&drag, &force}) {
        Pstream::listCombineGather(*l, plusEqOp<vector>());
        Pstream::listCombineScatter(*l);
    }

    std::vector<dem::Vec3> F(n), T(n, dem::Vec3::Zero());
    dragOnParticles_ = Zero;
    totalLoad_ = Zero;
    meanSlip_ = Zero;
    label withDrag = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (K_[i] > 0) {
            meanSlip_ += drag[i] / K_[i];
            ++withDrag;
        }
        vector f = drag[i] + force[i];
        // buoyancy: p carries no hydrostatic part, so the weight of displaced fluid is explicit
        if (pressureForce_ && inMesh_[i]) f -= rho_ * volume_[i] * g_;
        F[i] = toDem(f);
        dragOnParticles_ += drag[i];
        totalLoad_ += f;
    }
    if (withDrag) meanSlip_ /= scalar(withDrag);
    dem::setFluidLoads(ps, F, T);
}

void ParticleCoupling::writeLine(Ostream* os, const volVectorField& U) const {
    // the sums are collective: every rank takes part, rank 0 writes
    const vector loss = fluidDragLoss(U);
    const scalar solid = mappedSolidVolume();
    if (!os) return;
    *os << mesh_.time().value() << token::SPACE << mapped_;
    for (const vector* v : {&dragOnParticles_, &loss, &meanSlip_})
        *os << token::SPACE << v->x() << token::SPACE << v->y() << token::SPACE << v->z();
    *os << token::SPACE << solid << token::SPACE << particleVolume_ << nl;
}

vector ParticleCoupling::fluidDragLoss(const volVectorField& U) const {
    vector loss = Zero;
    forAll(KslV_, c) loss += KslV_[c] * U[c] - KvV_[c];
    reduce(loss, sumOp<vector>());
    return loss;
}

scalar ParticleCoupling::mappedSolidVolume() const {
    return gSum(solid_);
}

void ParticleCoupling::report(Ostream& os) const {
    const scalar solid = mappedSolidVolume(); // collective
    os << "Coupling: " << mapped_ << " particles mapped";
    if (lost_) os << " (" << lost_ << " outside the mesh)";
    os << ", drag on particles " << dragOnParticles_ << " N, fluid load " << totalLoad_
       << " N, solid volume " << solid << " of " << particleVolume_ << " m^3" << endl;
}

} // namespace demfoam
