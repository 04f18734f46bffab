#include "ParticleCoupling.H"

#include "fluid/FluidCoupling.hpp"
#include "sim/Simulation.hpp"

#include "fvm.H"
#include "zeroGradientFvPatchFields.H"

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
    start_.assign(n + 1, 0);
    shares_.clear();
    K_.assign(n, 0.0);
    volume_.assign(n, 0.0);
    v_.assign(n, dem::Vec3::Zero());

    // 1. the cells each particle's volume lies in, as this rank sees them
    std::vector<dem::Vec3> pts;
    pts.reserve(model_ == "centre" ? n : n * samples_ * samples_ * samples_);
    List<scalar> found(n, 0.0);
    std::vector<label> cellOfPoint;
    std::vector<std::size_t> firstPoint(n + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
        volume_[i] = dem::particleVolume(p, i);
        v_[i] = p.v[i];
        firstPoint[i] = pts.size();
        if (model_ == "centre")
            pts.push_back(p.x[i]);
        else
            dem::volumeSamplePoints(p, i, samples_, pts);
    }
    firstPoint[n] = pts.size();
    cellOfPoint.resize(pts.size());
    // most points lie in the cell of their particle's centre, or next to it, and most centres
    // in the cell they were in at the last map: search there before the whole mesh
    std::unordered_map<dem::ParticleId, label> lastCell;
    lastCell.swap(lastCell_);
    for (std::size_t i = 0; i < n; ++i) {
        const auto it = lastCell.find(p.id[i]);
        const label hint = it == lastCell.end() ? -1 : it->second;
        const label c0 = locate(toFoam(p.x[i]), hint);
        if (c0 >= 0) lastCell_.emplace(p.id[i], c0);
        for (std::size_t k = firstPoint[i]; k < firstPoint[i + 1]; ++k)
            cellOfPoint[k] = model_ == "centre" ? c0 : locate(toFoam(pts[k]), c0);
    }
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t k = firstPoint[i]; k < firstPoint[i + 1]; ++k)
            if (cellOfPoint[k] >= 0) found[i] += 1.0;
    // a particle's points may lie on several ranks: weights are shares of all found points
    Pstream::listCombineGather(found, plusEqOp<scalar>());
    Pstream::listCombineScatter(found);

    // 2. weights, and the fluid state at each particle (summed over ranks)
    List<scalar> epsAt(n, 0.0), nuAt(n, 0.0);
    List<vector> UAt(n, Zero);
    solid_ = 0.0;
    mapped_ = 0, lost_ = 0;
    particleVolume_ = 0;
    for (std::size_t i = 0; i < n; ++i) {
        start_[i] = static_cast<label>(shares_.size());
        particleVolume_ += volume_[i];
        if (found[i] == 0) continue;
        const scalar w = 1.0 / found[i];
        // a sub-point stands for a small cube of the particle, of side h (the lattice spacing):
        // the part of that cube beyond a face of its cell goes to the cell across, so the
        // mapped volume moves continuously as a particle crosses a face instead of jumping
        const double h = model_ == "centre" ? 0.0 : samplePitch(p, i);
        for (std::size_t k = firstPoint[i]; k < firstPoint[i + 1]; ++k) {
            const label c = cellOfPoint[k];
            if (c < 0) continue;
            scalar own = w;
            if (h > 0) {
                const point x = toFoam(pts[k]);
                for (const label f : mesh_.cells()[c]) {
                    const bool mine = mesh_.faceOwner()[f] == c;
                    // a boundary face (wall, or another rank's cells): the cube stays here
                    if (f >= mesh_.nInternalFaces()) continue;
                    const vector nf =
                        (mine ? 1.0 : -1.0) * mesh_.faceAreas()[f] / mag(mesh_.faceAreas()[f]);
                    const scalar inside = (mesh_.faceCentres()[f] - x) & nf; // >= 0
                    if (inside >= 0.5 * h) continue;
                    const scalar beyond = w * min(0.5, max(0.0, 0.5 - inside / h));
                    if (beyond <= 0) continue;
                    const label other = mine ? mesh_.faceNeighbour()[f] : mesh_.faceOwner()[f];
                    addShare(i, other, beyond);
                    own -= beyond;
                }
            }
            addShare(i, c, own);
        }
        for (label s = start_[i]; s < static_cast<label>(shares_.size()); ++s)
            solid_[shares_[s].cell] += shares_[s].weight * volume_[i];
    }
    start_[n] = static_cast<label>(shares_.size());
    inMesh_.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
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
    KslV_ = 0.0;
    KvV_ = Zero;
    shortestRelaxation_ = GREAT;
    for (std::size_t i = 0; i < n; ++i) {
        if (found[i] == 0) continue;
        DragInput in;
        in.voidFraction = epsAt[i];
        in.diameter = 2.0 * p.equivalentRadius(i);
        in.slip = mag(UAt[i] - toFoam(v_[i]));
        in.rho = rho_;
        in.mu = rho_ * nuAt[i];
        K_[i] = drag_->coefficient(in);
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

void ParticleCoupling::addShare(std::size_t i, label cell, scalar w) {
    // a particle has few cells: a linear search of its own shares keeps one per cell
    for (label s = start_[i]; s < static_cast<label>(shares_.size()); ++s)
        if (shares_[s].cell == cell) {
            shares_[s].weight += w;
            return;
        }
    shares_.push_back({cell, w});
}

double ParticleCoupling::samplePitch(const dem::ParticleStore& p, std::size_t i) const {
    const double half =
        p.isSphere(i) ? p.radius[i]
                      : p.shapes[static_cast<std::size_t>(p.shape[i])].geometry.halfAxes.maxCoeff();
    return 2.0 * half / double(samples_);
}

label ParticleCoupling::locate(const point& x, label hint) const {
    // face planes: exact for the convex cells of block and hex-dominant meshes, and a tenth
    // of the cost of the tet decomposition; the full search decides the rest
    if (hint >= 0) {
        if (mesh_.pointInCell(x, hint, polyMesh::FACE_PLANES)) return hint;
        const labelList& ring = mesh_.cellCells()[hint];
        for (const label c : ring)
            if (mesh_.pointInCell(x, c, polyMesh::FACE_PLANES)) return c;
        // across an edge or a corner of the hint: the neighbours' neighbours
        for (const label n : ring)
            for (const label c : mesh_.cellCells()[n])
                if (c != hint && mesh_.pointInCell(x, c, polyMesh::FACE_PLANES)) return c;
    }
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
    tmp<volVectorField> viscous;
    if (viscousForce_) viscous = fvc::laplacian(nuEff, U);
    // the drag (kept apart for the conservation check) and the other fluid forces, per share
    List<vector> drag(n, Zero), force(n, Zero);
    for (std::size_t i = 0; i < n; ++i) {
        for (label s = start_[i]; s < start_[i + 1]; ++s) {
            const Share& sh = shares_[s];
            drag[i] += sh.weight * K_[i] * (U[sh.cell] - toFoam(v_[i]));
            if (pressureForce_) force[i] -= sh.weight * rho_ * volume_[i] * gradP[sh.cell];
            if (viscousForce_) force[i] += sh.weight * rho_ * volume_[i] * viscous()[sh.cell];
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
