/*---------------------------------------------------------------------------*\
    Granular rheology of Chialvo, Sun & Sundaresan (2012) as an OpenFOAM
    viscosityModel. See ChialvoSunSundaresan.H.
\*---------------------------------------------------------------------------*/

#include "ChialvoSunSundaresan.H"
#include "addToRunTimeSelectionTable.H"
#include "fvcGrad.H"
#include "fvm.H"
#include "fvcSnGrad.H"
#include "surfaceInterpolate.H"
#include "localMin.H"
#include "upwind.H"
#include "gaussConvectionScheme.H"
#include "fvcDiv.H"
#include "mixedFvPatchFields.H"
#include "zeroGradientFvPatchFields.H"
#include "calculatedFvPatchFields.H"
#include "granularEntries.H"
#include "granularFields.H"

#include "granularRheology.hpp"

#include <ctime>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace viscosityModels
{
    defineTypeNameAndDebug(ChialvoSunSundaresan, 0);

    addToRunTimeSelectionTable
    (
        viscosityModel,
        ChialvoSunSundaresan,
        dictionary
    );
}
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::viscosityModels::ChialvoSunSundaresan::readCoeffs()
{
    const dictionary& dict = ChialvoSunSundaresanCoeffs_;

    material_ = granularEntries::material(dict);
    constants_ = granularEntries::constants(dict);

    // Bulk density: our entry, else the phase's rho (interFoam).
    rho_ =
        dict.found("rho")
      ? dimensionedScalar("rho", dimDensity, dict).value()
      : granularEntries::required
        (
            viscosityProperties_, "rho", dimDensity,
            "bulk density [kg/m3] of the granular material, > 0"
            " (in ChialvoSunSundaresanCoeffs or the phase dictionary)"
        );
    granularEntries::check(dict, [&]{ granular::requirePositive("rho", rho_); });

    regularisation_.nuMax =
        granularEntries::required(dict, "nuMax", dimViscosity, "viscosity cap [m2/s], > nuMin");
    regularisation_.nuMin = granularEntries::optional(dict, "nuMin", dimViscosity, 0);
    regularisation_.gammaDotMin =
        granularEntries::optional(dict, "gammaDotMin", dimless/dimTime, 1e-6);
    regularisation_.pressureMin = granularEntries::optional(dict, "pMin", dimPressure, 0);
    const word capForm = granularEntries::choice
    (
        dict, "capForm", {"hard", "harmonic"},
        "hard: nu = min(nu_law, nuMax); harmonic: nu = 1/(1/nu_law + 1/nuMax)"
    );
    regularisation_.capForm =
        capForm == "harmonic"
      ? granular::CapForm::harmonic
      : granular::CapForm::hard;
    granularEntries::check(dict, [&]{ granular::validate(regularisation_); });

    continuumPressure_.normalStressRatio =
        granularEntries::optional(dict, "normalStressRatio", dimless, 1);
    granularEntries::check(dict, [&]{ granular::validate(continuumPressure_); });

    wellPosed_ = granularEntries::wellPosed(dict, constants_, wellPosedForm_);

    pName_ = dict.getOrDefault<word>("p", "p");
    writeFields_ = dict.getOrDefault<Switch>("writeFields", false);
    pressureRelaxation_ = dict.getOrDefault<scalar>("pressureRelaxation", 0.2);
    if (!(pressureRelaxation_ > 0 && pressureRelaxation_ <= 1))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'pressureRelaxation' = " << pressureRelaxation_
            << " is out of range: the allowed range is (0, 1]" << nl
            << exit(FatalIOError);
    }

    readNonLocal(dict);
}


void Foam::viscosityModels::ChialvoSunSundaresan::readNonLocal
(
    const dictionary& coeffs
)
{
    nonLocal_ = coeffs.isDict("nonLocal");
    if (!nonLocal_)
    {
        if (coeffs.found("nonLocal"))
        {
            FatalIOErrorInFunction(coeffs)
                << "Entry 'nonLocal' must be a sub-dictionary"
                << " { amplitude ...; timeScale ...; }" << nl
                << exit(FatalIOError);
        }
        return;
    }
    const dictionary& dict = coeffs.subDict("nonLocal");
    granularEntries::checkOnly
    (
        dict,
        {"amplitude", "timeScale", "baseLength", "initialFluidity",
         "materialFraction", "restingAmplitude", "amplitudeInertialNumber",
         "amplitudeStress"}
    );
    nonLocalConstants_.amplitude = granularEntries::required
    (
        dict, "amplitude", dimless,
        "non-local amplitude A, in [0, 10] (0.3-0.9 for glass beads)"
    );
    granularEntries::check(dict, [&]{ granular::validate(nonLocalConstants_); });
    amplitudeDependence_.restingAmplitude =
        granularEntries::optional(dict, "restingAmplitude", dimless, 0);
    amplitudeDependence_.inertialNumber =
        granularEntries::optional(dict, "amplitudeInertialNumber", dimless, 1);
    amplitudeDependence_.stress =
        granularEntries::optional(dict, "amplitudeStress", dimPressure, 0);
    granularEntries::check
    (
        dict,
        [&]{ granular::validate(amplitudeDependence_, nonLocalConstants_); }
    );
    timeScale_ = granularEntries::required
    (
        dict, "timeScale", dimTime,
        "fluidity time scale t0 [s], > 0 (a few d/sqrt(p/rhoS))"
    );
    granularEntries::check
    (
        dict, [&]{ granular::requirePositive("timeScale", timeScale_); }
    );
    baseLength_ = granularEntries::optional(dict, "baseLength", dimless, 0);
    if (!(baseLength_ >= 0) || std::isinf(baseLength_))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'baseLength' = " << baseLength_
            << " is out of range: the allowed range is [0, inf)"
            << " (grain diameters; 0: g = 0 on the mixed patches)" << nl
            << exit(FatalIOError);
    }
    materialFraction_ =
        granularEntries::optional(dict, "materialFraction", dimless, 0);
    if (!(materialFraction_ >= 0 && materialFraction_ <= 1))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'materialFraction' = " << materialFraction_
            << " is out of range: the allowed range is [0, 1]"
            << " (the phase fraction below which a cell takes the local"
            << " model's nu)" << nl
            << exit(FatalIOError);
    }
    initialFluiditySet_ = dict.found("initialFluidity");
    const word start = dict.getOrDefault<word>("initialFluidity", "local");
    if (start != "local" && start != "read")
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'initialFluidity' = " << start << " is not allowed: the"
            << " allowed values are local (g = p/(rho nu) of the local model)"
            << " and read (the field file's values); without the entry: read"
            << " if the field file exists, else local" << nl
            << exit(FatalIOError);
    }
    initialFluidityLocal_ = start == "local";
    // The bound of mu: the hard law at the edge of dense flow.
    maxStressRatio_ = granular::etaHard(1.0, constants_);
}


Foam::word Foam::viscosityModels::ChialvoSunSundaresan::fluidityName() const
{
    return IOobject::groupName("fluidity", name_);
}


void Foam::viscosityModels::ChialvoSunSundaresan::createFluidity
(
    const volScalarField& nuLocal,
    const volScalarField& p
)
{
    const fvMesh& mesh = U_.mesh();
    // The start time's file: in interFoam the model sees its pressure, and
    // creates the fluidity, only in the first time step.
    const Time& time = U_.time();
    IOobject io
    (
        fluidityName(),
        time.timeName(time.startTime().value()),
        U_.db(),
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    );
    const bool present = io.typeHeaderOk<volScalarField>(true);
    bool local = initialFluiditySet_ ? initialFluidityLocal_ : !present;
    if (!local && !present)
    {
        FatalIOErrorInFunction(ChialvoSunSundaresanCoeffs_)
            << "Entry 'initialFluidity' = read: no field file "
            << fluidityName() << " in " << io.instance() << nl
            << exit(FatalIOError);
    }
    if (present)
    {
        fluidity_.reset(new volScalarField(io, mesh));
        if (fluidity_->dimensions() != dimless/dimTime)
        {
            FatalErrorInFunction
                << "Field " << fluidityName() << " has dimensions "
                << fluidity_->dimensions() << ": expected "
                << dimless/dimTime << exit(FatalError);
        }
        // A restart: the field a run wrote (non-uniform) is its state, which
        // initialFluidity local would throw away (0.orig's template is
        // uniform).
        if
        (
            local
         && gMax(fluidity_->primitiveField()) > gMin(fluidity_->primitiveField())
        )
        {
            Info<< "    initialFluidity local: " << fluidityName() << " in "
                << io.instance() << " is a written state (non-uniform):"
                << " continued from it" << endl;
            local = false;
        }
    }
    else
    {
        io.readOpt() = IOobject::NO_READ;
        fluidity_.reset
        (
            new volScalarField
            (
                io, mesh, dimensionedScalar(dimless/dimTime, Zero),
                zeroGradientFvPatchScalarField::typeName
            )
        );
    }
    volScalarField& g = fluidity_.ref();
    g.oldTime();  // store the old time from now on
    started_ = boolList(g.size(), !local);
    allStarted_ = !local;
    if (local)
    {
        g.primitiveFieldRef() = 0;
        startFluidity(nuLocal, p);
    }
    g.correctBoundaryConditions();

    label robin = 0;
    forAll(g.boundaryField(), patchi)
    {
        if (isA<mixedFvPatchScalarField>(g.boundaryField()[patchi]))
        {
            ++robin;
        }
    }
    Info<< "ChialvoSunSundaresan: non-local fluidity " << fluidityName()
        << ": A " << nonLocalConstants_.amplitude << ", t0 " << timeScale_
        << " s, diffusivity A^2 d^2 "
        << granular::fluidityDiffusivity(nonLocalConstants_, material_)
        << " m2";
    if (amplitudeDependence_.restingAmplitude > 0)
    {
        Info<< " in fast flow, A_rest "
            << amplitudeDependence_.restingAmplitude << " at rest (";
        if (amplitudeDependence_.stress > 0)
        {
            Info<< "by stress: exp(-I_g p/sigma_A), sigma_A "
                << amplitudeDependence_.stress << " Pa)";
        }
        else
        {
            Info<< "I_A " << amplitudeDependence_.inertialNumber << ")";
        }
    }
    Info<< ", yield ratio mu_s "
        << granular::nonLocalYieldRatio(constants_) << ", mu bounded by "
        << maxStressRatio_ << nl
        << "    boundary conditions "
        << (present ? "from the field file" : "zeroGradient everywhere (no field file: no wall is a sink of fluidity)")
        << ", " << robin << " mixed (Robin) patches g = l_b dg/dn, l_b "
        << baseLength_*material_.diameter << " m" << nl
        << "    the local model's nu where alpha < " << materialFraction_
        << " (materialFraction)" << nl
        << "    initial fluidity "
        << (local ? "from the local model's viscosity, g = p/(rho nu)" : "read")
        << endl;
    if (writeFields_)
    {
        cooperativityLength_.reset
        (
            new volScalarField
            (
                IOobject
                (
                    IOobject::groupName("xi", name_),
                    U_.time().timeName(),
                    U_.db(),
                    IOobject::NO_READ,
                    IOobject::AUTO_WRITE
                ),
                mesh,
                dimensionedScalar(dimLength, Zero)
            )
        );
    }
}


void Foam::viscosityModels::ChialvoSunSundaresan::startFluidity
(
    const volScalarField& nuLocal,
    const volScalarField& p
)
{
    volScalarField& g = fluidity_.ref();
    scalarField& g0 = g.oldTime().primitiveFieldRef();
    const volScalarField* alpha = phaseFraction();
    bool all = true;
    forAll(g, celli)
    {
        if (started_[celli])
        {
            continue;
        }
        // The solver's own pressure decides, not the law's floor pMin: with
        // pMin > 0 every cell would start at the first correct(), before
        // interFoam's pressure is hydrostatic, at g = pMin/(rho nuMax) (the
        // column collapse with pMin 1: g 7e-5 1/s for 0.05 where the column
        // stands on its base, a rigid block at nuMax that blew up within
        // 2 ms with the predictor on).
        const scalar pLaw = max(p[celli], regularisation_.pressureMin);
        if (granular::meanPressure(max(p[celli], 0.0), continuumPressure_) > 0)
        {
            g[celli] = granular::viscosityFluidity
            (
                nuLocal[celli], pLaw, rho_, continuumPressure_
            );
            g0[celli] = g[celli];
            started_[celli] = true;
        }
        else if (!alpha || (*alpha)[celli] >= 0.5)
        {
            // material still without pressure: later (not the other
            // phase's cells, where alpha is 0 to round-off and p may stay
            // below 0: the local model would be evaluated every step)
            all = false;
        }
    }
    reduce(all, andOp<bool>());
    allStarted_ = all;
}


bool Foam::viscosityModels::ChialvoSunSundaresan::changedSinceSolve
(
    const volScalarField& p
)
{
    const label timeIndex = U_.time().timeIndex();
    bool changed =
        timeIndex != solveTimeIndex_
     || solveU_.size() != U_.size() || solveP_.size() != p.size();
    if (!changed)
    {
        const vectorField& U = U_.primitiveField();
        forAll(U, celli)
        {
            if (U[celli] != solveU_[celli] || p[celli] != solveP_[celli])
            {
                changed = true;
                break;
            }
        }
    }
    // All ranks solve, or none: the solver's reductions are collective.
    reduce(changed, orOp<bool>());
    if (changed)
    {
        solveTimeIndex_ = timeIndex;
        solveU_ = U_.primitiveField();
        solveP_ = p.primitiveField();
    }
    return changed;
}


Foam::tmp<Foam::scalarField>
Foam::viscosityModels::ChialvoSunSundaresan::stressRatio
(
    const volScalarField& p,
    const surfaceScalarField& faceFraction
) const
{
    // The stress the momentum equation carries: the viscous traction
    // nu_f snGrad(U) of every face, with nu interpolated to the faces as the
    // solver's laplacian does, averaged into the cell by
    //     G = (1/V) sum_f (x_f - x_c) (nu_f snGrad(U)_f |S_f|),
    // which is nu grad(U) for a uniform stress (sum_f (x_f - x_c) S_f = V I)
    // and the mean of the two face stresses of a layer. Then |tau|/rho =
    // 2|symm G| (the core's shear rate of the tensor G). The cell's own
    // rho nu 2|D| would not do: where g -> 0 at a base nu varies like 1/g
    // and the cell values misjudge the stress (the chute of
    // tests/openfoam/cases/nonLocalChute: mu 13 % low in the second cell,
    // u_s 7.8 % below the reference on 32 cells, first order in the mesh).
    // Only the material's faces carry its stress: each face's traction is
    // weighted by the smaller phase fraction of its two cells, so a free
    // surface passes none (else the air's shear, times nu interpolated from
    // the grains' side, puts mu at its bound in the surface cells).
    const fvMesh& mesh = U_.mesh();
    const surfaceScalarField nuf(fvc::interpolate(nu_));
    const surfaceVectorField traction
    (
        faceFraction*nuf*fvc::snGrad(U_)*mesh.magSf()
    );
    const labelUList& owner = mesh.owner();
    const labelUList& neighbour = mesh.neighbour();
    const vectorField& C = mesh.C();
    const vectorField& Cf = mesh.Cf();
    volTensorField Gfield
    (
        IOobject("nuGradU", U_.time().timeName(), mesh),
        mesh,
        dimensionedTensor(dimViscosity/dimTime, Zero)
    );
    tensorField& G = Gfield.primitiveFieldRef();
    forAll(owner, facei)
    {
        const vector& t = traction[facei];
        G[owner[facei]] += (Cf[facei] - C[owner[facei]])*t;
        G[neighbour[facei]] -= (Cf[facei] - C[neighbour[facei]])*t;
    }
    forAll(mesh.boundary(), patchi)
    {
        const fvPatch& patch = mesh.boundary()[patchi];
        const vectorField& tp = traction.boundaryField()[patchi];
        const vectorField& Cfp = patch.Cf();
        const labelUList& cells = patch.faceCells();
        forAll(tp, facei)
        {
            G[cells[facei]] += (Cfp[facei] - C[cells[facei]])*tp[facei];
        }
    }
    G /= mesh.V();
    const tmp<volScalarField> tstress = granularFields::shearRate
    (
        Gfield, IOobject::groupName("kinematicShearStress", name_), false
    );
    const scalarField& stress = tstress();

    tmp<scalarField> tmu(new scalarField(mesh.nCells()));
    scalarField& mu = tmu.ref();
    forAll(mu, celli)
    {
        // |tau|/rho as nu = 1 m2/s times a rate: mu = rho |tau/rho|/p_mean.
        mu[celli] = granular::viscousStressRatio
        (
            1.0, stress[celli],
            max(p[celli], regularisation_.pressureMin), rho_,
            maxStressRatio_, continuumPressure_
        );
    }
    return tmu;
}


const Foam::volScalarField*
Foam::viscosityModels::ChialvoSunSundaresan::phaseFraction() const
{
    return U_.mesh().findObject<volScalarField>
    (
        IOobject::groupName("alpha", viscosityProperties_.dictName())
    );
}


Foam::tmp<Foam::surfaceScalarField>
Foam::viscosityModels::ChialvoSunSundaresan::materialFaceFraction() const
{
    const fvMesh& mesh = U_.mesh();
    const volScalarField* alpha = phaseFraction();
    if (!alpha)
    {
        return surfaceScalarField::New
        (
            "materialFaceFraction", mesh, dimensionedScalar("one", dimless, 1.0)
        );
    }
    const volScalarField clipped(min(max(*alpha, scalar(0)), scalar(1)));
    tmp<surfaceScalarField> tw(localMin<scalar>(mesh).interpolate(clipped));
    tw.ref().rename("materialFaceFraction");
    return tw;
}


Foam::tmp<Foam::surfaceScalarField>
Foam::viscosityModels::ChialvoSunSundaresan::materialFlux() const
{
    // interFoam's flux of the phase (MULES), else alpha_f phi, else phi
    // (single-phase solvers); none if the solver has no flux called phi.
    const fvMesh& mesh = U_.mesh();
    const word phase = viscosityProperties_.dictName();
    const surfaceScalarField* alphaPhi = mesh.findObject<surfaceScalarField>
    (
        IOobject::groupName("alphaPhi0", phase)
    );
    if (alphaPhi && alphaPhi->dimensions() == dimVolume/dimTime)
    {
        return tmp<surfaceScalarField>(new surfaceScalarField
        (
            "materialFlux", *alphaPhi
        ));
    }
    const surfaceScalarField* phi = mesh.findObject<surfaceScalarField>("phi");
    if (!phi || phi->dimensions() != dimVolume/dimTime)
    {
        return tmp<surfaceScalarField>();
    }
    const volScalarField* alpha = phaseFraction();
    if (!alpha)
    {
        return tmp<surfaceScalarField>(new surfaceScalarField
        (
            "materialFlux", *phi
        ));
    }
    return tmp<surfaceScalarField>(new surfaceScalarField
    (
        "materialFlux",
        fvc::interpolate(min(max(*alpha, scalar(0)), scalar(1)))*(*phi)
    ));
}


Foam::tmp<Foam::surfaceScalarField>
Foam::viscosityModels::ChialvoSunSundaresan::fluidityDiffusion
(
    const scalarField& mu,
    const volScalarField& p
) const
{
    const fvMesh& mesh = U_.mesh();
    const volScalarField& g = fluidity_();
    const scalar constant =
        granular::fluidityDiffusivity(nonLocalConstants_, material_);
    if (!(amplitudeDependence_.restingAmplitude > 0))
    {
        return tmp<surfaceScalarField>::New
        (
            IOobject("fluidityDiffusivity", U_.time().timeName(), mesh),
            mesh, dimensionedScalar("fluidityDiffusivity", dimArea, constant)
        );
    }
    // D(g) of the old g (lagged: the matrix stays an M-matrix). A face takes
    // the mean of D over the fluidities between its two sides, at the face's
    // mu and p (linear weights): the steady flux through it where D depends
    // on g (fluidityDiffusionSecant). A non-coupled patch face takes it
    // between its cell's g and its own g_b, at the cell's mu and the mean of
    // the cell's and the face's p. The mean of the two sides' D instead gave
    // a wall at g = 0 the resting D over half a cell, a sink of fluidity that
    // fell only as the cells did (-8 % in u_s on 32 cells across a 20 d
    // layer: validation/nonLocal/openFoamChain).
    auto secant = [&](scalar g1, scalar g2, scalar stressRatio, scalar pressure)
    {
        return granular::fluidityDiffusionSecant
        (
            g1, g2, stressRatio,
            max(pressure, regularisation_.pressureMin), nonLocalConstants_,
            amplitudeDependence_, material_, continuumPressure_
        );
    };
    // cell values with their coupled patches evaluated: the neighbour side
    auto withNeighbours = [&](const scalarField& cells, const word& name)
    {
        tmp<volScalarField> tf
        (
            new volScalarField
            (
                IOobject(name, U_.time().timeName(), mesh),
                mesh, dimensionedScalar(dimless, Zero),
                calculatedFvPatchScalarField::typeName
            )
        );
        tf.ref().primitiveFieldRef() = cells;
        tf.ref().correctBoundaryConditions();
        return tf;
    };
    const tmp<volScalarField> gCells = withNeighbours(g, "fluidityCells");
    const tmp<volScalarField> muCells = withNeighbours(mu, "stressRatioCells");
    const tmp<volScalarField> pCells = withNeighbours(p, "pressureCells");

    tmp<surfaceScalarField> tD
    (
        new surfaceScalarField
        (
            IOobject("fluidityDiffusivity", U_.time().timeName(), mesh),
            mesh, dimensionedScalar("fluidityDiffusivity", dimArea, constant)
        )
    );
    surfaceScalarField& D = tD.ref();
    const surfaceScalarField& w = mesh.weights();
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    forAll(own, facei)
    {
        const label P = own[facei], N = nei[facei];
        const scalar f = w[facei];
        D[facei] = secant
        (
            g[P], g[N], f*mu[P] + (1 - f)*mu[N], f*p[P] + (1 - f)*p[N]
        );
    }
    forAll(D.boundaryField(), patchi)
    {
        fvsPatchScalarField& Dp = D.boundaryFieldRef()[patchi];
        const labelUList& cells = mesh.boundary()[patchi].faceCells();
        if (mesh.boundary()[patchi].coupled())
        {
            const scalarField gN(gCells().boundaryField()[patchi].patchNeighbourField());
            const scalarField muN(muCells().boundaryField()[patchi].patchNeighbourField());
            const scalarField pN(pCells().boundaryField()[patchi].patchNeighbourField());
            const scalarField& wp = w.boundaryField()[patchi];
            forAll(Dp, facei)
            {
                const label celli = cells[facei];
                const scalar f = wp[facei];
                Dp[facei] = secant
                (
                    g[celli], gN[facei], f*mu[celli] + (1 - f)*muN[facei],
                    f*p[celli] + (1 - f)*pN[facei]
                );
            }
            continue;
        }
        const fvPatchScalarField& gp = g.boundaryField()[patchi];
        const fvPatchScalarField& pp = p.boundaryField()[patchi];
        forAll(Dp, facei)
        {
            const label celli = cells[facei];
            Dp[facei] = secant
            (
                g[celli], gp[facei], mu[celli], 0.5*(p[celli] + pp[facei])
            );
        }
    }
    return tD;
}


void Foam::viscosityModels::ChialvoSunSundaresan::solveFluidity
(
    const scalarField& mu,
    const volScalarField& p,
    const surfaceScalarField& faceFraction
)
{
    volScalarField& g = fluidity_.ref();
    const fvMesh& mesh = U_.mesh();

    // The Robin patches: g_b = (1 - f) g_c with f = 1/(1 + l_b deltaCoeffs)
    // is g_b = l_b (g_c - g_b) deltaCoeffs, g = l_b dg/dn into the domain.
    const scalar lb = baseLength_*material_.diameter;
    forAll(g.boundaryField(), patchi)
    {
        fvPatchScalarField& gp = g.boundaryFieldRef()[patchi];
        if (isA<mixedFvPatchScalarField>(gp))
        {
            mixedFvPatchScalarField& m = refCast<mixedFvPatchScalarField>(gp);
            m.refValue() = 0;
            m.refGrad() = 0;
            m.valueFraction() = 1/(1 + lb*mesh.boundary()[patchi].deltaCoeffs());
        }
    }

    volScalarField::Internal Su
    (
        IOobject("fluiditySu", U_.time().timeName(), mesh),
        mesh, dimensionedScalar(dimless/dimTime, Zero)
    );
    volScalarField::Internal Sp
    (
        IOobject("fluiditySp", U_.time().timeName(), mesh),
        mesh, dimensionedScalar(dimless, Zero)
    );
    // The phase's fraction (interFoam): the source is the phase's, so it
    // is weighted by alpha in [0, 1]; the other phase (air) has none.
    const volScalarField* alpha = phaseFraction();
    scalar muSum = 0, volume = 0;
    forAll(Su, celli)
    {
        const scalar pLaw = max(p[celli], regularisation_.pressureMin);
        const scalar w = alpha ? min(max((*alpha)[celli], 0.0), 1.0) : 1.0;
        if
        (
            !(w > 0)
         || !(granular::meanPressure(max(pLaw, 0.0), continuumPressure_) > 0)
        )
        {
            continue;  // no material or no contact pressure: g only diffuses
        }
        const granular::FluiditySource s = granular::fluiditySource
        (
            g[celli], mu[celli], pLaw, material_, constants_, wellPosedForm(),
            continuumPressure_
        );
        Su[celli] = w*s.explicitPart;
        Sp[celli] = w*s.implicitCoefficient;
        muSum += w*mu[celli]*mesh.V()[celli];
        volume += w*mesh.V()[celli];
    }
    reduce(muSum, sumOp<scalar>());
    reduce(volume, sumOp<scalar>());
    meanStressRatio_ = volume > 0 ? muSum/volume : 0;

    const dimensionedScalar t0("timeScale", dimTime, timeScale_);
    const tmp<surfaceScalarField> D = fluidityDiffusion(mu, p);
    // The fluidity is the material's: it moves with it and diffuses only
    // through it. Per unit volume of the mixture, with w the phase fraction
    // (1 without one) and F the material's volumetric flux,
    //     t0 (w ddt(g) + div(F g) - g div(F)) - div(D w_f grad(g)) = w s(g),
    // i.e. t0 w Dg/Dt: an emptied cell keeps no say, a filled one takes the
    // fluidity of the grains that flow in, and the free surface (w_f =
    // min(w_own, w_nei) = 0) passes no flux: dg/dn = 0, whatever the air
    // holds. Upwind keeps the matrix an M-matrix (g >= 0). In layer flows
    // (u normal to grad g) the transport term vanishes.
    volScalarField::Internal weight
    (
        IOobject("fluidityWeight", U_.time().timeName(), mesh),
        mesh, dimensionedScalar("one", dimless, 1.0)
    );
    if (alpha)
    {
        // a floor keeps the rows of empty cells (no flux, no source) regular
        weight.field() = min(max(alpha->primitiveField(), 1e-6), 1.0);
    }
    fvScalarMatrix gEqn
    (
        t0*(weight*fvm::ddt(g))
      - fvm::laplacian(D()*faceFraction, g)
     ==
        Su + fvm::Sp(Sp, g)
    );
    const tmp<surfaceScalarField> tflux = materialFlux();
    if (tflux.valid())
    {
        const surfaceScalarField& F = tflux();
        fv::gaussConvectionScheme<scalar> upwindTransport
        (
            mesh, F, tmp<surfaceInterpolationScheme<scalar>>
            (
                new upwind<scalar>(mesh, F)
            )
        );
        gEqn += t0*(upwindTransport.fvmDiv(F, g) - fvm::Sp(fvc::div(F), g));
    }
    // Steady solvers (ddtSchemes steadyState): relaxationFactors of
    // fvSolution, equations "fluidity.*" and fields "fluidity.*", as for
    // any other field (none given: none applied).
    gEqn.relax();
    gEqn.solve();
    g.relax();

    // Bounded: an M-matrix keeps g >= 0; clip what a scheme that is not
    // one left below 0.
    label negative = 0;
    scalar least = 0;
    forAll(g, celli)
    {
        if (g[celli] < 0)
        {
            ++negative;
            least = min(least, g[celli]);
            g[celli] = 0;
        }
    }
    g.correctBoundaryConditions();
    if (U_.time().writeTime())
    {
        reduce(negative, sumOp<label>());
        reduce(least, minOp<scalar>());
        if (negative > 0)
        {
            Info<< "ChialvoSunSundaresan: fluidity below 0 in " << negative
                << " cells (least " << least << " 1/s), clipped to 0" << endl;
        }
    }

    if (cooperativityLength_.valid())
    {
        scalarField& xi = cooperativityLength_.ref();
        forAll(xi, celli)
        {
            xi[celli] = granular::cooperativityLength
            (
                mu[celli], nonLocalConstants_, material_, constants_
            );
        }
        cooperativityLength_->correctBoundaryConditions();
    }
}


Foam::tmp<Foam::volScalarField>
Foam::viscosityModels::ChialvoSunSundaresan::fluidityNu
(
    const volScalarField& p
) const
{
    const volScalarField& g = fluidity_();
    tmp<volScalarField> tnu
    (
        volScalarField::New
        (
            IOobject::groupName("nuCalc", name_),
            U_.mesh(),
            dimensionedScalar(dimViscosity, Zero)
        )
    );
    volScalarField& nu = tnu.ref();
    auto viscosity = [&](scalar fluidity, scalar pressure)
    {
        return granular::fluidityViscosity
        (
            fluidity, pressure, rho_, regularisation_, continuumPressure_
        );
    };
    forAll(nu, celli)
    {
        nu[celli] = viscosity(g[celli], p[celli]);
    }
    // A face of a non-coupled patch carries the stress of the half cell
    // next to it: its viscosity is that of the half cell's mean fluidity,
    // (g_b + g_c)/2 for g linear across it (the exact wall stress of g
    // rising linearly from g_b = 0 at a rough base; the face's own g_b = 0
    // would put nuMax on the wall: the first cell at rest, u_s 1.9 % low at
    // A = 0 on 32 cells, and the pressure solver's iterations 4.3 times the
    // local model's in validation/nonLocal/openFoamCost). Without diffusion
    // (A = 0) g has no boundary condition: the cell's g.
    const bool diffusion =
        granular::fluidityDiffusivity(nonLocalConstants_, material_) > 0;
    volScalarField::Boundary& nuBf = nu.boundaryFieldRef();
    forAll(nuBf, patchi)
    {
        if (nuBf[patchi].coupled())
        {
            continue;
        }
        const scalarField gc(g.boundaryField()[patchi].patchInternalField());
        const scalarField gp
        (
            diffusion ? scalarField(0.5*(g.boundaryField()[patchi] + gc)) : gc
        );
        const scalarField& pp = p.boundaryField()[patchi];
        scalarField& nup = nuBf[patchi];
        forAll(nup, facei)
        {
            nup[facei] = viscosity(gp[facei], pp[facei]);
        }
    }
    return tnu;
}


Foam::tmp<Foam::volScalarField>
Foam::viscosityModels::ChialvoSunSundaresan::materialNu
(
    const tmp<volScalarField>& tnuFluidity,
    const volScalarField& shearRate,
    const volScalarField& p
) const
{
    // The fluidity is the material's: where a cell (or patch face) holds
    // little of it (the other phase of interFoam) the phase's nu is the
    // local model's, as without the option. Else the air next to the
    // grains, whose fluidity no source keeps up, takes nuMax (g -> 0), and
    // the mixture's viscosity there (alpha rho nu) holds the air in place
    // under an advancing front: air trapped under the deposit.
    const volScalarField* alpha = phaseFraction();
    if (!alpha || materialFraction_ <= 0)
    {
        return tnuFluidity;
    }
    // Below materialFraction a cell counts as the other phase (the header).
    tmp<volScalarField> tnu(tnuFluidity.ptr());
    volScalarField& nu = tnu.ref();
    const tmp<volScalarField> tnuLocal = calcNu(shearRate, p);
    const volScalarField& nuLocal = tnuLocal();
    forAll(nu, celli)
    {
        if ((*alpha)[celli] < materialFraction_)
        {
            nu[celli] = nuLocal[celli];
        }
    }
    volScalarField::Boundary& nuBf = nu.boundaryFieldRef();
    forAll(nuBf, patchi)
    {
        const scalarField& ap = alpha->boundaryField()[patchi];
        const scalarField& nlp = nuLocal.boundaryField()[patchi];
        scalarField& nup = nuBf[patchi];
        forAll(nup, facei)
        {
            if (ap[facei] < materialFraction_)
            {
                nup[facei] = nlp[facei];
            }
        }
    }
    return tnu;
}


void Foam::viscosityModels::ChialvoSunSundaresan::checkCoeffsEntries() const
{
    // Without the sub-dictionary the entries are the phase dictionary's own,
    // with the solver's entries among them.
    if (viscosityProperties_.isDict(typeName + "Coeffs"))
    {
        granularEntries::checkKnown
        (
            ChialvoSunSundaresanCoeffs_,
            {
                "rho", "softness", "regularisation", "p", "nuMax", "nuMin",
                "gammaDotMin", "pMin", "capForm", "pressureRelaxation",
                "normalStressRatio", "writeFields", "nonLocal"
            }
        );
    }
}


Foam::tmp<Foam::volScalarField>
Foam::viscosityModels::ChialvoSunSundaresan::dynamicPressure() const
{
    if (!U_.db().foundObject<volScalarField>(pName_))
    {
        return tmp<volScalarField>();
    }
    const volScalarField& p = U_.db().lookupObject<volScalarField>(pName_);

    if (p.dimensions() == dimPressure)
    {
        return tmp<volScalarField>(p);
    }
    if (p.dimensions() == dimPressure/dimDensity)
    {
        return p*dimensionedScalar("rho", dimDensity, rho_);
    }
    FatalErrorInFunction
        << "Pressure field '" << pName_ << "' has dimensions "
        << p.dimensions() << ": expected " << dimPressure
        << " (dynamic) or " << dimPressure/dimDensity << " (kinematic)"
        << exit(FatalError);
    return tmp<volScalarField>();
}


const Foam::volScalarField&
Foam::viscosityModels::ChialvoSunSundaresan::lawPressure
(
    const volScalarField& p
)
{
    if (pressureRelaxation_ == 1)
    {
        return p;
    }
    const label timeIndex = U_.time().timeIndex();
    if (!pRelaxed_.valid())
    {
        // Start from the written relaxed pressure (restart), else from p.
        IOobject io
        (
            IOobject::groupName("pLaw", name_),
            U_.time().timeName(),
            U_.db(),
            IOobject::READ_IF_PRESENT,
            IOobject::AUTO_WRITE
        );
        if (io.typeHeaderOk<volScalarField>(true))
        {
            pRelaxed_.reset(new volScalarField(io, U_.mesh()));
        }
        else
        {
            pRelaxed_.reset(new volScalarField(io, p));
        }
        pRelaxedOld_.reset(new volScalarField("pLawOld", pRelaxed_()));
        pRelaxedTimeIndex_ = timeIndex;
        return pRelaxed_();
    }
    if (timeIndex != pRelaxedTimeIndex_)
    {
        pRelaxedOld_() = pRelaxed_();
        pRelaxedTimeIndex_ = timeIndex;
    }
    // From the previous step's value, however often correct() is called
    // within a step (outer correctors).
    pRelaxed_() =
        pRelaxedOld_() + pressureRelaxation_*(p - pRelaxedOld_());
    return pRelaxed_();
}


Foam::scalar Foam::viscosityModels::ChialvoSunSundaresan::capInertialNumber
(
    const scalar p
) const
{
    const scalar gammaDotCap = granular::shearRateAtViscosityCap
    (
        p, rho_, material_, constants_, regularisation_, wellPosedForm(),
        continuumPressure_
    );
    return granular::inertialNumber
    (
        gammaDotCap, granular::meanPressure(p, continuumPressure_), material_
    );
}


Foam::viscosityModels::setUpCheck::law
Foam::viscosityModels::ChialvoSunSundaresan::setUpLaw() const
{
    setUpCheck::law model
    {
        !wellPosed_,
        regularisation_.nuMax,
        rho_,
        pName_,
        [this](const scalar p){ return capInertialNumber(p); },
        nullptr,
        nullptr,
        nullptr,
        nullptr,
        nullptr
    };
    if (nonLocal_)
    {
        model.cooperativityLength = [this](const scalar mu)
        {
            return granular::cooperativityLength
            (
                mu, nonLocalConstants_, material_, constants_
            );
        };
        model.stoppingHeight = [this](const scalar mu)
        {
            return granular::stoppingHeight
            (
                mu, nonLocalConstants_, material_, constants_, baseLength_
            );
        };
        model.meanStressRatio = [this](){ return meanStressRatio_; };
        if (amplitudeDependence_.restingAmplitude > 0)
        {
            // The rest state is the constant-amplitude law at A_rest
            granular::NonLocalConstants atRest = nonLocalConstants_;
            atRest.amplitude =
                granular::restingAmplitude
                (
                    nonLocalConstants_, amplitudeDependence_
                );
            model.restingCooperativityLength = [this, atRest](const scalar mu)
            {
                return granular::cooperativityLength
                (
                    mu, atRest, material_, constants_
                );
            };
            model.startingHeight = [this, atRest](const scalar mu)
            {
                return granular::stoppingHeight
                (
                    mu, atRest, material_, constants_, baseLength_
                );
            };
        }
    }
    return model;
}


void Foam::viscosityModels::ChialvoSunSundaresan::reportLaw() const
{
    const granular::ModelConstants& c = constants_;
    Info<< "ChialvoSunSundaresan granular rheology for " << name_ << nl
        << "    d " << material_.diameter << " m, rhoS "
        << material_.solidDensity << " kg/m3, k " << material_.stiffness
        << " N/m, rho " << rho_ << " kg/m3" << nl
        << "    pressure field " << pName_ << " (kinematic: times rho)" << nl;
    granularEntries::reportConstants(Info, c);

    const granular::Interval wellPosed = granular::wellPosedRange(c);
    Info<< "    hard-particle law of the paper well posed (Barker et al. 2015)"
        << " for " << wellPosed.lower << " < I < " << wellPosed.upper
        << "; ill posed outside" << nl;

    if (wellPosed_)
    {
        const granular::WellPosedForm& f = wellPosedForm_;
        Info<< "    regularisation wellPosed: below I_N = " << f.jointI
            << " eta_hard = sqrt(" << f.alpha << "/ln(A/I)), ln A = "
            << f.logA << " (Barker & Gray 2017, joined C1): well posed for"
            << " 0 < I < " << f.upperI << "; no yield stress (eta "
            << granular::etaHardWellPosed(1e-3, c, f) << " at I = 1e-3, "
            << granular::etaHardWellPosed(1e-6, c, f) << " at I = 1e-6)"
            << nl;
        if (c.alpha2 > 0)
        {
            Info<< "    softness as in the paper for " << f.jointI
                << " <= I <= " << f.upperI << " and p <= "
                << continuumPressure_.normalStressRatio
                  *granular::pressureFromDimensionless(f.pHatLimit, material_)
                << " Pa, frozen outside: eta never falls as gammaDot rises"
                << nl;
        }
    }
    else if (c.alpha2 > 0)
    {
        Info<< "    rate-weakening (ill-posed: eta falls as gammaDot rises at"
            << " fixed p) for gammaDot [1/s] in:" << nl;
        for (const scalar p : {1.0, 1e1, 1e2, 1e3, 1e4, 1e5})
        {
            // p is the continuum's pressure; the law sees p_mean = p/r.
            const scalar pMean = granular::meanPressure(p, continuumPressure_);
            const scalar pHat = granular::dimensionlessPressure(pMean, material_);
            Info<< "        p " << p << " Pa:";
            const auto weakening = granular::rateWeakeningIntervals(pHat, c);
            for (const granular::Interval& i : weakening)
            {
                Info<< " ["
                    << granular::shearRateFromInertialNumber(i.lower, pMean, material_)
                    << ", "
                    << granular::shearRateFromInertialNumber(i.upper, pMean, material_)
                    << "]";
            }
            Info<< (weakening.empty() ? " none" : "")
                << "  (searched over 1e-12 < I < 1e3)" << nl;
        }
    }
    if (continuumPressure_.normalStressRatio == 1)
    {
        Info<< "    normalStressRatio 1: p is the mean pressure (the paper's)"
            << nl;
    }
    else
    {
        Info<< "    normalStressRatio " << continuumPressure_.normalStressRatio
            << ": p is the gradient-direction normal stress, the law is"
            << " evaluated at p_mean = p/" << continuumPressure_.normalStressRatio
            << nl;
    }
    Info<< "    pressure seen by the law relaxed by " << pressureRelaxation_
        << " per time step (pressureRelaxation; 1: as solved)" << nl;
    Info<< "    regularisation: gammaDot >= " << regularisation_.gammaDotMin
        << " 1/s, " << regularisation_.nuMin << " <= nu <= "
        << regularisation_.nuMax << " m2/s, the law's pressure >= "
        << regularisation_.pressureMin << " Pa (pMin)" << nl
        << "    capForm "
        << (
               regularisation_.capForm == granular::CapForm::harmonic
             ? "harmonic: nu = 1/(1/nu_law + 1/nuMax) (smooth; nu_law/nuMax"
               " below the law where it flows)"
             : "hard: nu = min(nu_law, nuMax)"
           )
        << nl
        << "    nuMax makes the material Newtonian below I_cap(p)"
        << (wellPosed_ ? ":" : " (ill posed between I_cap and the lower bound):")
        << nl;
    for (const scalar p : {1.0, 1e1, 1e2, 1e3, 1e4, 1e5})
    {
        Info<< "        p " << p << " Pa: I_cap " << capInertialNumber(p) << nl;
    }
    Info<< endl;
}


Foam::tmp<Foam::volScalarField>
Foam::viscosityModels::ChialvoSunSundaresan::shearRate() const
{
    return granularFields::shearRate
    (
        fvc::grad(U_), IOobject::groupName("shearRate", name_), false
    );
}


Foam::tmp<Foam::volScalarField>
Foam::viscosityModels::ChialvoSunSundaresan::calcNu
(
    const volScalarField& shearRate,
    const volScalarField& p
) const
{
    tmp<volScalarField> tnu
    (
        volScalarField::New
        (
            IOobject::groupName("nuCalc", name_),
            U_.mesh(),
            dimensionedScalar(dimViscosity, Zero)
        )
    );
    volScalarField& nu = tnu.ref();

    auto viscosity = [&](scalar gammaDot, scalar pressure)
    {
        return granular::kinematicViscosity
        (
            gammaDot, pressure, rho_, material_, constants_, regularisation_,
            wellPosedForm(), continuumPressure_
        );
    };

    forAll(nu, celli)
    {
        nu[celli] = viscosity(shearRate[celli], p[celli]);
    }
    // Coupled patches (processor, cyclic) take the neighbouring cells' nu
    // through correctBoundaryConditions(), as in a serial run; the others
    // from the face values of gammaDot and p.
    volScalarField::Boundary& nuBf = nu.boundaryFieldRef();
    forAll(nuBf, patchi)
    {
        if (nuBf[patchi].coupled())
        {
            continue;
        }
        const scalarField& shearRatep = shearRate.boundaryField()[patchi];
        const scalarField& pp = p.boundaryField()[patchi];
        scalarField& nup = nuBf[patchi];
        forAll(nup, facei)
        {
            nup[facei] = viscosity(shearRatep[facei], pp[facei]);
        }
    }
    return tnu;
}


void Foam::viscosityModels::ChialvoSunSundaresan::updateDiagnostics
(
    const volScalarField& shearRate,
    const volScalarField& p
)
{
    const bool writeTime = U_.time().writeTime();
    if (diagnostics_.empty() && !writeTime)
    {
        return;
    }

    label flowing = 0, weakening = 0;
    forAll(shearRate, celli)
    {
        granular::LocalState s{0, 0, 0, 0, 0, granular::Regime::intermediate};
        const bool loaded = p[celli] > 0;
        if (loaded)
        {
            s = granular::localState
            (
                max(shearRate[celli], regularisation_.gammaDotMin),
                p[celli], material_, constants_, wellPosedForm(),
                continuumPressure_
            );
            if (!wellPosed_ && shearRate[celli] > regularisation_.gammaDotMin)
            {
                ++flowing;
                if
                (
                    granular::stressRatioRateSlope
                    (
                        s.inertialNumber, s.pHat, constants_
                    ) < 0
                )
                {
                    ++weakening;
                }
            }
        }
        if (!diagnostics_.empty())
        {
            diagnostics_[0][celli] = s.inertialNumber;
            diagnostics_[1][celli] = s.gammaHat;
            diagnostics_[2][celli] = s.eta;
            diagnostics_[3][celli] = s.phi;
            // 0 quasi-static, 1 intermediate, 2 inertial, -1 no contact pressure
            diagnostics_[4][celli] = loaded ? static_cast<int>(s.regime) : -1;
        }
    }

    if (writeTime)
    {
        reduce(flowing, sumOp<label>());
        reduce(weakening, sumOp<label>());
        if (weakening > 0)
        {
            Info<< "ChialvoSunSundaresan: " << weakening << " of " << flowing
                << " flowing cells are on the rate-weakening (ill-posed)"
                << " branch of eta(I, gammaHat)" << endl;
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::viscosityModels::ChialvoSunSundaresan::ChialvoSunSundaresan
(
    const word& name,
    const dictionary& viscosityProperties,
    const volVectorField& U,
    const surfaceScalarField& phi
)
:
    viscosityModel(name, viscosityProperties, U, phi),
    ChialvoSunSundaresanCoeffs_
    (
        viscosityProperties.optionalSubDict(typeName + "Coeffs")
    ),
    material_(),
    constants_(),
    regularisation_(),
    continuumPressure_(),
    wellPosed_(true),
    wellPosedForm_(),
    rho_(0),
    pName_("p"),
    writeFields_(false),
    pressureRelaxation_(1),
    pRelaxed_(),
    pRelaxedOld_(),
    pRelaxedTimeIndex_(-1),
    nu_
    (
        IOobject
        (
            name,
            U_.time().timeName(),
            U_.db(),
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        U_.mesh(),
        dimensionedScalar(dimViscosity, Zero)
    ),
    diagnostics_(),
    setUpCheck_(U_, viscosityProperties.dictName()),
    nonLocal_(false),
    nonLocalConstants_{0},
    amplitudeDependence_{0, 1, 0},
    timeScale_(1),
    baseLength_(0),
    materialFraction_(0),
    initialFluidityLocal_(true),
    initialFluiditySet_(false),
    maxStressRatio_(1),
    fluidity_(),
    correctCpuTime_(0),
    correctCalls_(0),
    solveTimeIndex_(-1),
    solveU_(),
    solveP_(),
    started_(),
    allStarted_(true),
    cooperativityLength_(),
    meanStressRatio_(0)
{
    checkCoeffsEntries();
    readCoeffs();
    reportLaw();
    if (writeFields_)
    {
        const wordList names{"I", "gammaHat", "eta", "solidFraction", "regime"};
        diagnostics_.setSize(names.size());
        forAll(names, i)
        {
            diagnostics_.set
            (
                i,
                new volScalarField
                (
                    IOobject
                    (
                        IOobject::groupName(names[i], name),
                        U_.time().timeName(),
                        U_.db(),
                        IOobject::NO_READ,
                        IOobject::AUTO_WRITE
                    ),
                    U_.mesh(),
                    dimensionedScalar(dimless, Zero)
                )
            );
        }
    }
    correct();
}


// * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * * //

void Foam::viscosityModels::ChialvoSunSundaresan::correct()
{
    // DebugSwitches { ChialvoSunSundaresan 1; }: the CPU time of correct()
    // summed and printed at write times (validation/nonLocal/openFoamCost).
    const std::clock_t start = debug ? std::clock() : 0;
    correctViscosity();
    if (debug)
    {
        correctCpuTime_ += double(std::clock() - start)/CLOCKS_PER_SEC;
        ++correctCalls_;
        if (U_.time().writeTime())
        {
            Info<< "ChialvoSunSundaresan: correct() CPU time " << correctCpuTime_
                << " s in " << correctCalls_ << " calls, "
                << U_.time().timeIndex() - U_.time().startTimeIndex()
                << " time steps" << endl;
        }
    }
}


void Foam::viscosityModels::ChialvoSunSundaresan::correctViscosity()
{
    const tmp<volScalarField> tp = dynamicPressure();
    if (!tp.valid())
    {
        // interFoam builds its mixture before p exists (after p_rgh): until
        // then the material carries no pressure. Single-phase solvers read p
        // first, and in the time loop p exists (a misspelt entry p would
        // leave nu = nuMin without a word).
        if
        (
            U_.time().timeIndex() > U_.time().startTimeIndex()
         || !U_.db().foundObject<volScalarField>("p_rgh")
        )
        {
            FatalIOErrorInFunction(ChialvoSunSundaresanCoeffs_)
                << "Entry 'p' = " << pName_ << ": no such pressure field;"
                << " registered volScalarFields: "
                << flatOutput(U_.db().sortedNames<volScalarField>()) << nl
                << exit(FatalIOError);
        }
        nu_ = dimensionedScalar("nuMin", dimViscosity, regularisation_.nuMin);
        return;
    }
    setUpCheck_.check(setUpLaw(), tp());
    const volScalarField& p = lawPressure(tp());
    const tmp<volScalarField> tshearRate = shearRate();
    if (!nonLocal_)
    {
        nu_ = calcNu(tshearRate(), p);
    }
    else
    {
        // The stress the momentum equation carries is the last viscosity's;
        // at the start the initial fluidity's (initialFluidity local: the
        // local model's viscosity).
        if (!fluidity_.valid())
        {
            createFluidity(calcNu(tshearRate(), p)(), p);
            nu_ = materialNu(fluidityNu(p), tshearRate(), p);
            nu_.correctBoundaryConditions();
        }
        else if (!allStarted_)
        {
            // interFoam's first pressure is not hydrostatic (p < 0 in the
            // grains until p_rgh is solved and the law's relaxed pressure
            // follows): each cell takes the local model's fluidity when its
            // pressure first turns positive.
            startFluidity(calcNu(tshearRate(), p)(), p);
        }
        // Before the time loop (the model's construction) nothing to solve.
        // Within a time step only when U or p changed: interFoam corrects
        // the viscosity three times per step, twice with the U and p of the
        // first (its alpha sub-steps), which would triple the cost (the
        // alpha weighting of the source changes only through MULES's
        // correction).
        if
        (
            U_.time().timeIndex() > U_.time().startTimeIndex()
         && changedSinceSolve(p)
        )
        {
            const tmp<surfaceScalarField> faceFraction =
                materialFaceFraction();
            solveFluidity(stressRatio(p, faceFraction()), p, faceFraction());
            nu_ = materialNu(fluidityNu(p), tshearRate(), p);
        }
        else if (U_.time().timeIndex() == U_.time().startTimeIndex())
        {
            nu_ = materialNu(fluidityNu(p), tshearRate(), p);
        }
    }
    nu_.correctBoundaryConditions();
    updateDiagnostics(tshearRate(), p);
}


bool Foam::viscosityModels::ChialvoSunSundaresan::read
(
    const dictionary& viscosityProperties
)
{
    viscosityModel::read(viscosityProperties);

    ChialvoSunSundaresanCoeffs_ =
        viscosityProperties.optionalSubDict(typeName + "Coeffs");
    checkCoeffsEntries();
    readCoeffs();
    setUpCheck_.reset();  // the entries may have changed what applies

    return true;
}


// ************************************************************************* //
