/*---------------------------------------------------------------------------*\
    Granular rheology of Chialvo, Sun & Sundaresan (2012) as the particle-
    phase stress of twoPhaseEulerFoam. See ChialvoSunSundaresanPhaseStress.H.
\*---------------------------------------------------------------------------*/

#include "ChialvoSunSundaresanPhaseStress.H"
#include "granularEntries.H"
#include "granularFields.H"
#include "fvc.H"
#include "fvm.H"
#include "surfaceInterpolationScheme.H"

#include "granularRheology.hpp"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

// Zero gradient on every patch that is not coupled: the particle pressure's
// face values there are the cells' (the solver's particle-pressure flux is
// zero on such patches too: pPrime is 0 there).
wordList zeroGradientTypes(const volScalarField& alpha)
{
    wordList types(alpha.boundaryField().size(), "zeroGradient");
    forAll(types, patchi)
    {
        if (alpha.boundaryField()[patchi].coupled())
        {
            types[patchi] = alpha.boundaryField()[patchi].type();
        }
    }
    return types;
}

// The same value everywhere in the field, within a relative tolerance.
bool uniformAt(const volScalarField& field, scalar value, scalar tolerance)
{
    const scalar lo = gMin(field.primitiveField());
    const scalar hi = gMax(field.primitiveField());
    return mag(lo - value) <= tolerance*value && mag(hi - value) <= tolerance*value;
}

// The smallest pPrime [Pa]: nothing next to any pressure a grain carries.
const scalar pPrimeFloor = 1e-10;

// The default bound of the k/d the particle pressure sees [Pa]: a settling
// pile (tests/openfoam/eulerPileAtRest.sh) keeps its grains up to about
// this stiffness and ejects 16-83 % of them at 10-2.7e4 times it (the
// header, "Where it departs from the law").
const scalar pressureStiffnessMaxDefault = 3e6;

// The face velocity of the grains between two cells: the linear
// interpolation weighted also by each cell's solid fraction (the grains'
// velocity next to an empty cell); unchanged where neither has grains.
void weightBySolidFraction
(
    vector& Uface,
    const scalar w,
    const scalar alphaOwn,
    const scalar alphaNei,
    const vector& UOwn,
    const vector& UNei
)
{
    const scalar a = w*max(alphaOwn, scalar(0));
    const scalar b = (1 - w)*max(alphaNei, scalar(0));
    if (a + b > VSMALL)
    {
        Uface = (a*UOwn + b*UNei)/(a + b);
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * //

void Foam::RASModels::ChialvoSunSundaresanPhaseStress::readCoeffs()
{
    const dictionary& dict = coeffDict_;

    granularEntries::checkKnown
    (
        dict,
        {
            "softness", "regularisation", "nuMax", "gammaDotMin", "phiDilute", "pPrimeMax",
            "pressureStiffnessMax",
            "normalStressRatio", "rateGradient", "rateStrain", "writeFields"
        }
    );
    material_ = granularEntries::material(dict);
    constants_ = granularEntries::constants(dict);
    wellPosed_ = granularEntries::wellPosed(dict, constants_, wellPosedForm_);

    regularisation_.nuMax = granularEntries::required
    (
        dict, "nuMax", dimViscosity, "viscosity cap [m2/s], > 0"
    );
    regularisation_.nuMin = 0;
    regularisation_.gammaDotMin =
        granularEntries::optional(dict, "gammaDotMin", dimless/dimTime, 1e-6);
    granularEntries::check(dict, [&]{ granular::validate(regularisation_); });

    continuumPressure_.normalStressRatio =
        granularEntries::optional(dict, "normalStressRatio", dimless, 1);
    granularEntries::check
    (
        dict, [&]{ granular::validate(continuumPressure_); }
    );

    form_.phiDilute =
        granularEntries::optional(dict, "phiDilute", dimless, 0.45);
    // pressureStiffnessMax [Pa]: the bound of the k/d the particle pressure
    // law sees (0: the grains' own).
    const scalar stiffnessMax = granularEntries::optional
    (
        dict, "pressureStiffnessMax", dimPressure, pressureStiffnessMaxDefault
    );
    granularEntries::check
    (
        dict,
        [&]{ granular::requireNonNegative("pressureStiffnessMax", stiffnessMax); }
    );
    pressureMaterial_ = material_;
    if
    (
        stiffnessMax > 0
     && material_.stiffness/material_.diameter > stiffnessMax
    )
    {
        pressureMaterial_.stiffness = stiffnessMax*material_.diameter;
    }
    // pPrimeMax [Pa]: the bound of dp_s/dalpha at phiC, 10 k/d (of the
    // pressure's grains) by default.
    const scalar pressureScale =
        pressureMaterial_.stiffness/pressureMaterial_.diameter;
    const scalar pPrimeMax =
        granularEntries::optional(dict, "pPrimeMax", dimPressure, 10*pressureScale);
    granularEntries::check
    (
        dict, [&]{ granular::requireNonNegative("pPrimeMax", pPrimeMax); }
    );
    form_.slopeMax = pPrimeMax/pressureScale;
    granularEntries::check
    (
        dict, [&]{ granular::validate(form_, constants_); }
    );

    rateGradient_ = dict.getOrDefault<Switch>("rateGradient", true);
    rateStrain_ = granularEntries::optional(dict, "rateStrain", dimless, 0.1);
    if (!(rateStrain_ > 0 && rateStrain_ <= 10))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'rateStrain' = " << rateStrain_
            << " is out of range: the allowed range is (0, 10]" << nl
            << exit(FatalIOError);
    }
    writeFields_ = dict.getOrDefault<Switch>("writeFields", false);

    // The law's grains must be the phase's: the solver (drag, inertia) uses
    // the phase's density and diameter.
    const scalar tolerance = 1e-6;
    if (!uniformAt(phase_.rho(), material_.solidDensity, tolerance))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'rhoS' = " << material_.solidDensity
            << " differs from the density of phase " << phase_.name()
            << " (" << gMin(phase_.rho().primitiveField()) << " to "
            << gMax(phase_.rho().primitiveField()) << " kg/m3): give the"
            << " phase's density (a rhoConst thermo) or correct rhoS" << nl
            << exit(FatalIOError);
    }
    const tmp<volScalarField> td(phase_.d());
    if (!uniformAt(td(), material_.diameter, tolerance))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'd' = " << material_.diameter
            << " differs from the diameter of phase " << phase_.name()
            << " (" << gMin(td().primitiveField()) << " to "
            << gMax(td().primitiveField()) << " m, its diameterModel)" << nl
            << exit(FatalIOError);
    }
}


void Foam::RASModels::ChialvoSunSundaresanPhaseStress::report() const
{
    Info<< "ChialvoSunSundaresan particle-phase stress for phase "
        << phase_.name() << nl;
    Info<< "    d " << material_.diameter << " m, rhoS "
        << material_.solidDensity << " kg/m3, k " << material_.stiffness
        << " N/m" << nl;
    granularEntries::reportConstants(Info, constants_);
    if (wellPosed_)
    {
        Info<< "    regularisation wellPosed: below I_N = "
            << wellPosedForm_.jointI << " eta_hard = sqrt("
            << wellPosedForm_.alpha << "/ln(A/I)), ln A = "
            << wellPosedForm_.logA << " (Barker & Gray 2017, joined C1)"
            << nl;
    }
    else
    {
        Info<< "    regularisation paper: the law as published" << nl;
    }
    Info<< "    particle pressure p_s = (k/d) s(alpha) pHat(alpha, gammaHat),"
        << " s = 1 for alpha >= phiDilute = " << form_.phiDilute
        << ", ~ alpha^2 below" << nl;
    if (pressureMaterial_.stiffness < material_.stiffness)
    {
        Info<< "    the particle pressure's grains: k = "
            << pressureMaterial_.stiffness << " N/m (k/d bounded by"
            << " pressureStiffnessMax = "
            << pressureMaterial_.stiffness/pressureMaterial_.diameter
            << " Pa; nu_s keeps k = " << material_.stiffness << " N/m)" << nl;
    }
    Info<< "    dp_s/dalpha at phiC bounded by pPrimeMax = "
        << form_.slopeMax*pressureMaterial_.stiffness/pressureMaterial_.diameter
        << " Pa: the quasi-static branch shifted by "
        << granular::quasiStaticOffset(form_, constants_) << " in alpha" << nl
        << "    rate part of grad(p_s) "
        << (
               rateGradient_
             ? "added to the momentum balance (rateGradient on)"
             : "left out: only pPrime grad(alpha) (rateGradient off)"
           )
        << nl
        << "    nu_s <= nuMax = " << regularisation_.nuMax
        << " m2/s, gammaDot >= " << regularisation_.gammaDotMin << " 1/s"
        << nl
        << "    at rest (quasi-static branch): p_s, alpha, pPrime = dp_s/dalpha,"
        << " sqrt(pPrime/rhoS):" << nl;
    for (const scalar p : {1e1, 1e2, 1e3, 1e4})
    {
        const scalar pHat =
            granular::dimensionlessPressure(p, pressureMaterial_);
        const scalar phi = granular::volumeFraction(pHat, 0, constants_);
        const scalar pPrime = granular::pressureFromDimensionless
        (
            granular::phasePressure(phi, 0, constants_, form_).phiSlope,
            pressureMaterial_
        );
        Info<< "        " << p << " Pa: alpha " << phi << ", pPrime "
            << pPrime << " Pa, " << Foam::sqrt(pPrime/material_.solidDensity)
            << " m/s" << nl;
    }
    Info<< endl;

    // Measured (a pile poured at phiC under air, 0.3 s): at the DEM's soft
    // grains, k/d = 2.6e6 Pa, it keeps its grains to 1e-6; with the
    // particle pressure's k/d at 10, 100 and 2.7e4 times that it ejects 16,
    // 40 and 83 % of them through its open top while it settles (with
    // pPrimeMax 2.6e7 Pa: 3-30 % at 10 times, the time step collapses at
    // 100). pressureStiffnessMax (default 3e6 Pa) keeps it below.
    const scalar pressureScale =
        pressureMaterial_.stiffness/pressureMaterial_.diameter;
    if (pressureScale > pressureStiffnessMaxDefault*(1 + 1e-9))
    {
        Info<< "ChialvoSunSundaresan: warning: the particle pressure's k/d = "
            << pressureScale
            << " Pa is stiffer than the grains this model was measured to"
            << " run with in twoPhaseEulerFoam (k/d <= 3e6"
            << " Pa; a settling pile of 10 times stiffer grains ejected 16 %"
            << " of them); leave pressureStiffnessMax at its default (3e6 Pa)"
            << nl << endl;
    }
}


Foam::scalar Foam::RASModels::ChialvoSunSundaresanPhaseStress::pressure
(
    scalar alpha,
    scalar gammaDot
) const
{
    // The phase's isotropic pressure stands for r times the law's mean
    // pressure (normalStressRatio r: the gradient-direction normal stress).
    return continuumPressure_.normalStressRatio*granular::pressureFromDimensionless
    (
        granular::phasePressure
        (
            min(max(alpha, scalar(0)), scalar(1)),
            granular::dimensionlessShearRate(gammaDot, pressureMaterial_),
            constants_,
            form_
        ).pHat,
        pressureMaterial_
    );
}


void Foam::RASModels::ChialvoSunSundaresanPhaseStress::updatePressure() const
{
    forAll(ps_, celli)
    {
        ps_[celli] = pressure(alpha_[celli], pressureShearRate_[celli]);
    }
    ps_.correctBoundaryConditions();
}


Foam::scalar Foam::RASModels::ChialvoSunSundaresanPhaseStress::tangent
(
    scalar alpha,
    scalar gammaDot
) const
{
    return max
    (
        continuumPressure_.normalStressRatio*granular::pressureFromDimensionless
        (
            granular::phasePressure
            (
                min(max(alpha, scalar(0)), scalar(1)),
                granular::dimensionlessShearRate(gammaDot, pressureMaterial_),
                constants_,
                form_
            ).phiSlope,
            pressureMaterial_
        ),
        pPrimeFloor
    );
}


Foam::RASModels::ChialvoSunSundaresanPhaseStress::CellState
Foam::RASModels::ChialvoSunSundaresanPhaseStress::cellState
(
    scalar alpha,
    scalar gammaDot
) const
{
    return {alpha, gammaDot, pressure(alpha, gammaDot), tangent(alpha, gammaDot)};
}


Foam::RASModels::ChialvoSunSundaresanPhaseStress::FaceSplit
Foam::RASModels::ChialvoSunSundaresanPhaseStress::faceSplit
(
    const CellState& own,
    const CellState& nei
) const
{
    // p_N - p_P = [P(alpha_N, g_l) - P(alpha_P, g_l)] + [P(alpha_h, g_h) -
    // P(alpha_h, g_l)] exactly, with g_l, g_h the smaller and larger of the
    // two shear rates and alpha_h the solid fraction of the cell that shears
    // faster: a change with alpha at one shear rate (the secant, carried by
    // pPrime) and a change with the shear rate at one alpha (explicit).
    // Of the four P, two are the cells' own p_s; the face needs only
    // P(alpha_h, g_l).
    const bool ownFaster = own.gammaDot > nei.gammaDot;
    const CellState& fast = ownFaster ? own : nei;
    const CellState& slow = ownFaster ? nei : own;
    const scalar fastAtSlowRate = pressure(fast.alpha, slow.gammaDot);
    const scalar rateChange = fast.p - fastAtSlowRate;
    const scalar pNeiAtSlowRate = ownFaster ? nei.p : fastAtSlowRate;
    const scalar pOwnAtSlowRate = ownFaster ? fastAtSlowRate : own.p;

    FaceSplit split;
    split.dAlpha = nei.alpha - own.alpha;
    split.secant =
        mag(split.dAlpha) > SMALL
      ? (pNeiAtSlowRate - pOwnAtSlowRate)/split.dAlpha
      : tangent(0.5*(own.alpha + nei.alpha), slow.gammaDot);
    split.rateChange = ownFaster ? -rateChange : rateChange;

    // The weight that makes w t_P + (1 - w) t_N the secant: the secant lies
    // between the tangents wherever the slope is monotone between the two
    // solid fractions; elsewhere the nearer tangent (the rest is explicit).
    const scalar tOwn = own.tangent;
    const scalar tNei = nei.tangent;
    split.weight =
        mag(tOwn - tNei) > SMALL*max(tOwn, tNei)
      ? min(max((split.secant - tNei)/(tOwn - tNei), scalar(0)), scalar(1))
      : 0.5;
    split.coefficient = split.weight*tOwn + (1 - split.weight)*tNei;
    return split;
}


Foam::tmp<Foam::volScalarField>
Foam::RASModels::ChialvoSunSundaresanPhaseStress::pressureSlope() const
{
    tmp<volScalarField> tslope
    (
        new volScalarField
        (
            IOobject
            (
                IOobject::groupName("pPrime", U_.group()),
                runTime_.timeName(),
                mesh_,
                IOobject::NO_READ,
                IOobject::NO_WRITE
            ),
            mesh_,
            dimensionedScalar(dimPressure, Zero),
            ps_.boundaryField().types()
        )
    );
    volScalarField& slope = tslope.ref();
    forAll(slope, celli)
    {
        slope[celli] = tangent(alpha_[celli], pressureShearRate_[celli]);
    }
    slope.correctBoundaryConditions();

    // No particle-pressure flux through walls and open patches (as the
    // solver's own models, whose pPrime is 0 there).
    volScalarField::Boundary& slopeBf = slope.boundaryFieldRef();
    forAll(slopeBf, patchi)
    {
        if (!slopeBf[patchi].coupled())
        {
            slopeBf[patchi] == pPrimeFloor;
        }
    }
    return tslope;
}


const Foam::List<Foam::RASModels::ChialvoSunSundaresanPhaseStress::FaceSplit>&
Foam::RASModels::ChialvoSunSundaresanPhaseStress::faceSplits() const
{
    const volScalarField::Boundary& alphaBf = alpha_.boundaryField();
    const volScalarField::Boundary& rateBf = pressureShearRate_.boundaryField();
    // the neighbour cells' alpha and rate across each coupled patch
    PtrList<scalarField> alphaOut(alphaBf.size());
    PtrList<scalarField> rateOut(alphaBf.size());
    DynamicList<scalar> inputs(2*mesh_.nCells());
    inputs.append(alpha_.primitiveField());
    inputs.append(pressureShearRate_.primitiveField());
    forAll(alphaBf, patchi)
    {
        if (mesh_.boundary()[patchi].coupled())
        {
            alphaOut.set(patchi, alphaBf[patchi].patchNeighbourField().ptr());
            rateOut.set(patchi, rateBf[patchi].patchNeighbourField().ptr());
            inputs.append(alphaOut[patchi]);
            inputs.append(rateOut[patchi]);
        }
    }
    if
    (
        inputs.size() == splitInputs_.size()
     && std::equal(inputs.begin(), inputs.end(), splitInputs_.begin())
    )
    {
        return splits_;
    }

    List<CellState> cells(mesh_.nCells());
    forAll(cells, celli)
    {
        cells[celli] = cellState(alpha_[celli], pressureShearRate_[celli]);
    }
    DynamicList<FaceSplit> splits(mesh_.nFaces());
    const labelUList& owner = mesh_.owner();
    const labelUList& neighbour = mesh_.neighbour();
    forAll(owner, facei)
    {
        splits.append(faceSplit(cells[owner[facei]], cells[neighbour[facei]]));
    }
    forAll(alphaBf, patchi)
    {
        if (!alphaOut.set(patchi))  // not coupled
        {
            continue;
        }
        const labelUList& faceCells = alphaBf[patchi].patch().faceCells();
        forAll(alphaOut[patchi], facei)
        {
            splits.append
            (
                faceSplit
                (
                    cells[faceCells[facei]],
                    cellState(alphaOut[patchi][facei], rateOut[patchi][facei])
                )
            );
        }
    }
    splits_.transfer(splits);
    splitInputs_.transfer(inputs);
    return splits_;
}


template<class FaceFunction>
Foam::tmp<Foam::surfaceScalarField>
Foam::RASModels::ChialvoSunSundaresanPhaseStress::perFace
(
    const word& name,
    const dimensionSet& dims,
    const FaceFunction& value
) const
{
    tmp<surfaceScalarField> tfield
    (
        surfaceScalarField::New(name, mesh_, dimensionedScalar(dims, Zero))
    );
    surfaceScalarField& field = tfield.ref();
    const List<FaceSplit>& splits = faceSplits();
    label spliti = 0;
    forAll(field, facei)
    {
        field[facei] = value(splits[spliti++], facei, -1);
    }
    surfaceScalarField::Boundary& fieldBf = field.boundaryFieldRef();
    forAll(fieldBf, patchi)
    {
        fvsPatchScalarField& fieldp = fieldBf[patchi];
        if (!mesh_.boundary()[patchi].coupled())  // as faceSplits()
        {
            fieldp = 0;
            continue;
        }
        forAll(fieldp, facei)
        {
            fieldp[facei] = value(splits[spliti++], facei, patchi);
        }
    }
    return tfield;
}


Foam::tmp<Foam::surfaceScalarField>
Foam::RASModels::ChialvoSunSundaresanPhaseStress::pPrimeWeights() const
{
    return perFace
    (
        IOobject::groupName("pPrimeWeights", U_.group()),
        dimless,
        [](const FaceSplit& split, label, label) { return split.weight; }
    );
}


Foam::tmp<Foam::volVectorField>
Foam::RASModels::ChialvoSunSundaresanPhaseStress::rateGradientForce() const
{
    // Per face, what the solver's pPrime snGrad(alpha) (with the secant
    // weights) leaves of snGrad(p_s): the change of p_s with the shear rate
    // at one solid fraction, and the secant where no weight reaches it.
    // Explicit, lagged by the shear rate of the last correct(); zero on
    // walls and open patches (no particle-pressure flux there, as for
    // pPrime).
    const surfaceScalarField& deltaCoeffs = mesh_.deltaCoeffs();
    const surfaceScalarField& magSf = mesh_.magSf();
    const tmp<surfaceScalarField> tflux = perFace
    (
        "rateGradientFlux",
        dimPressure*dimArea/dimLength,
        [&](const FaceSplit& split, label facei, label patchi)
        {
            const scalar rest =
                split.rateChange
              + (split.secant - split.coefficient)*split.dAlpha;
            return
                patchi < 0
              ? rest*deltaCoeffs[facei]*magSf[facei]
              : rest*deltaCoeffs.boundaryField()[patchi][facei]
               *magSf.boundaryField()[patchi][facei];
        }
    );
    return fvc::reconstruct(tflux());
}


Foam::tmp<Foam::volTensorField>
Foam::RASModels::ChialvoSunSundaresanPhaseStress::grainVelocityGradient() const
{
    // Gauss's gradient with face velocities weighted by the solid fraction
    // of the two cells: next to an empty cell (a free surface, the air
    // above a jet) the face takes the grains' velocity, not the residual
    // phase's (at rest, or falling at its terminal velocity), which would
    // shear the surface cell at hundreds of 1/s and give it kPa of the law's
    // rate-dependent pressure. Boundary faces as fvc::grad.
    tmp<volTensorField> tgradU(fvc::grad(U_));
    const surfaceScalarField& w = mesh_.weights();
    const labelUList& owner = mesh_.owner();
    const labelUList& neighbour = mesh_.neighbour();
    surfaceVectorField Uf(fvc::interpolate(U_));
    forAll(owner, facei)
    {
        const label own = owner[facei], nei = neighbour[facei];
        weightBySolidFraction
        (
            Uf[facei], w[facei], alpha_[own], alpha_[nei], U_[own], U_[nei]
        );
    }
    surfaceVectorField::Boundary& UfBf = Uf.boundaryFieldRef();
    forAll(UfBf, patchi)
    {
        fvsPatchVectorField& Ufp = UfBf[patchi];
        if (!Ufp.coupled())
        {
            continue;
        }
        const scalarField& wp = w.boundaryField()[patchi];
        const fvPatchScalarField& alphap = alpha_.boundaryField()[patchi];
        const scalarField alphaIn(alphap.patchInternalField());
        const scalarField alphaOut(alphap.patchNeighbourField());
        const vectorField UIn(U_.boundaryField()[patchi].patchInternalField());
        const vectorField UOut(U_.boundaryField()[patchi].patchNeighbourField());
        forAll(Ufp, facei)
        {
            weightBySolidFraction
            (
                Ufp[facei], wp[facei], alphaIn[facei], alphaOut[facei],
                UIn[facei], UOut[facei]
            );
        }
    }
    tgradU.ref().primitiveFieldRef() =
        fvc::surfaceIntegrate(mesh_.Sf()*Uf)().primitiveField();
    // Coupled patches (processor, cyclic) take the neighbouring cells' new
    // values, as in a serial run; the others keep fvc::grad's.
    tgradU.ref().correctBoundaryConditions();
    return tgradU;
}


void Foam::RASModels::ChialvoSunSundaresanPhaseStress::relaxPressureShearRate()
{
    // Once per time step, from the value at the end of the previous step
    // (however often correct() is called within a step), implicitly:
    // d gammaDot_p/dt = (gammaDot - gammaDot_p) max(gammaDot, gammaDot_p)/rateStrain.
    const label timeIndex = runTime_.timeIndex();
    if (timeIndex != pressureShearRateTimeIndex_)
    {
        pressureShearRateOld_ = pressureShearRate_.primitiveField();
        pressureShearRateTimeIndex_ = timeIndex;
    }
    const scalar deltaT = runTime_.deltaTValue();
    forAll(pressureShearRate_, celli)
    {
        const scalar old = pressureShearRateOld_[celli];
        const scalar gammaDot = shearRate_[celli];
        const scalar rate = deltaT*max(gammaDot, old)/rateStrain_;
        pressureShearRate_[celli] = (old + rate*gammaDot)/(1 + rate);
    }
    pressureShearRate_.correctBoundaryConditions();
}


void Foam::RASModels::ChialvoSunSundaresanPhaseStress::checkSetUp()
{
    setUpChecked_ = true;
    const label timeIndex = runTime_.timeIndex();
    if (pPrimeTimeIndex_ == timeIndex && schemeTimeIndex_ != timeIndex)
    {
        // Measured: with the solver's linear mean of pPrime a packing's top
        // layer explodes into its free surface; with the harmonic mean
        // grains fall into it unopposed (header, "How the pressure ...").
        FatalErrorInFunction
            << "ChialvoSunSundaresan (phase " << phase_.name() << "): the"
            << " solver's particle-pressure coefficient is not interpolated"
            << " with the secant scheme. Add to system/fvSchemes:" << nl
            << "    interpolationSchemes { \"interpolate\\(.*pPrime\\."
            << phase_.name() << ".*\\)\" particlePressureSecant "
            << phase_.name() << "; }" << nl << exit(FatalError);
    }
}


void Foam::RASModels::ChialvoSunSundaresanPhaseStress::updateDiagnostics()
{
    if (diagnostics_.empty())
    {
        return;
    }
    forAll(shearRate_, celli)
    {
        const scalar gammaDot = shearRate_[celli];
        const scalar p = granular::meanPressure(ps_[celli], continuumPressure_);
        const scalar gammaHat =
            granular::dimensionlessShearRate(gammaDot, material_);
        scalar I = 0, eta = 0, regime = -1;
        if (p > 0)
        {
            I = granular::inertialNumber(gammaDot, p, material_);
            eta = granular::stressRatio
            (
                I, gammaHat, granular::dimensionlessPressure(p, material_),
                constants_, wellPosed_ ? &wellPosedForm_ : nullptr
            );
            // The pressure law's regime: at the particle pressure's grains.
            regime = static_cast<int>
            (
                granular::regime
                (
                    min(max(alpha_[celli], scalar(0)), scalar(1)),
                    granular::dimensionlessShearRate
                    (
                        gammaDot, pressureMaterial_
                    ),
                    constants_
                )
            );
        }
        diagnostics_[0][celli] = I;
        diagnostics_[1][celli] = gammaHat;
        diagnostics_[2][celli] = eta;
        diagnostics_[3][celli] = regime;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::RASModels::ChialvoSunSundaresanPhaseStress::ChialvoSunSundaresanPhaseStress
(
    const volScalarField& alpha,
    const volScalarField& rho,
    const volVectorField& U,
    const surfaceScalarField& alphaRhoPhi,
    const surfaceScalarField& phi,
    const transportModel& phase,
    const word& propertiesName,
    const word& type
)
:
    baseModel
    (
        type,
        alpha,
        rho,
        U,
        alphaRhoPhi,
        phi,
        phase,
        propertiesName
    ),
    phase_(phase),
    material_(),
    pressureMaterial_(),
    constants_(),
    wellPosed_(true),
    wellPosedForm_(),
    form_(),
    regularisation_(),
    continuumPressure_(),
    rateGradient_(true),
    rateStrain_(0.1),
    writeFields_(false),
    shearRate_
    (
        IOobject
        (
            IOobject::groupName("shearRate", U.group()),
            U.time().timeName(),
            U.mesh(),
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        U.mesh(),
        dimensionedScalar(dimless/dimTime, Zero)
    ),
    pressureShearRate_
    (
        IOobject
        (
            IOobject::groupName("pressureShearRate", U.group()),
            U.time().timeName(),
            U.mesh(),
            IOobject::READ_IF_PRESENT,
            IOobject::AUTO_WRITE
        ),
        U.mesh(),
        dimensionedScalar(dimless/dimTime, Zero),
        zeroGradientTypes(alpha)
    ),
    pressureShearRateOld_(pressureShearRate_.primitiveField()),
    pressureShearRateTimeIndex_
    (
        pressureShearRate_.headerOk() ? U.time().timeIndex() : -1
    ),
    ps_
    (
        IOobject
        (
            IOobject::groupName("ps", U.group()),
            U.time().timeName(),
            U.mesh(),
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        U.mesh(),
        dimensionedScalar(dimPressure, Zero),
        zeroGradientTypes(alpha)
    ),
    diagnostics_(),
    pPrimeTimeIndex_(-1),
    schemeTimeIndex_(-1),
    setUpChecked_(false)
{
    readCoeffs();
    report();
    if (writeFields_)
    {
        const wordList names{"I", "gammaHat", "eta", "regime"};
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
                        IOobject::groupName(names[i], U.group()),
                        U.time().timeName(),
                        U.mesh(),
                        IOobject::NO_READ,
                        IOobject::AUTO_WRITE
                    ),
                    U.mesh(),
                    dimensionedScalar(dimless, Zero)
                )
            );
        }
    }
    correct();

    if (type == typeName)
    {
        printCoeffs(type);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::RASModels::ChialvoSunSundaresanPhaseStress::read()
{
    if (baseModel::read())
    {
        readCoeffs();
        return true;
    }
    return false;
}


Foam::tmp<Foam::volScalarField>
Foam::RASModels::ChialvoSunSundaresanPhaseStress::k() const
{
    NotImplemented;
    return nut_;
}


Foam::tmp<Foam::volScalarField>
Foam::RASModels::ChialvoSunSundaresanPhaseStress::epsilon() const
{
    NotImplemented;
    return nut_;
}


Foam::tmp<Foam::volSymmTensorField>
Foam::RASModels::ChialvoSunSundaresanPhaseStress::R() const
{
    return tmp<volSymmTensorField>::New
    (
        IOobject
        (
            IOobject::groupName("R", U_.group()),
            runTime_.timeName(),
            mesh_,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        mesh_,
        dimensioned<symmTensor>(dimensionSet(0, 2, -2, 0, 0), Zero)
    );
}


Foam::tmp<Foam::volScalarField>
Foam::RASModels::ChialvoSunSundaresanPhaseStress::pPrime() const
{
    pPrimeTimeIndex_ = runTime_.timeIndex();
    return pressureSlope();
}


Foam::tmp<Foam::surfaceScalarField>
Foam::RASModels::ChialvoSunSundaresanPhaseStress::schemeWeights() const
{
    schemeTimeIndex_ = runTime_.timeIndex();
    return pPrimeWeights();
}


Foam::tmp<Foam::surfaceScalarField>
Foam::RASModels::ChialvoSunSundaresanPhaseStress::pPrimef() const
{
    return surfaceInterpolationScheme<scalar>::interpolate
    (
        pPrime(), pPrimeWeights()
    );
}


Foam::tmp<Foam::volSymmTensorField>
Foam::RASModels::ChialvoSunSundaresanPhaseStress::devRhoReff() const
{
    return tmp<volSymmTensorField>::New
    (
        IOobject
        (
            IOobject::groupName("devRhoReff", U_.group()),
            runTime_.timeName(),
            mesh_,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        -(alpha_*rho_*nut_)*dev(twoSymm(fvc::grad(U_)))
    );
}


Foam::tmp<Foam::fvVectorMatrix>
Foam::RASModels::ChialvoSunSundaresanPhaseStress::divDevRhoReff
(
    volVectorField& U
) const
{
    tmp<fvVectorMatrix> tEqn
    (
      - fvm::laplacian(alpha_*rho_*nut_, U)
      - fvc::div((alpha_*rho_*nut_)*dev2(T(fvc::grad(U))))
    );
    if (rateGradient_)
    {
        tEqn.ref() += rateGradientForce();
    }
    return tEqn;
}


void Foam::RASModels::ChialvoSunSundaresanPhaseStress::correct()
{
    shearRate_ = granularFields::shearRate
    (
        grainVelocityGradient(), shearRate_.name(), true
    );
    if (pressureShearRateTimeIndex_ < 0)
    {
        // At the start without a written pressureShearRate: the flow's own
        // (a case started moving starts with its rate-dependent pressure).
        pressureShearRate_ = shearRate_;
        pressureShearRate_.correctBoundaryConditions();
        pressureShearRateOld_ = pressureShearRate_.primitiveField();
        pressureShearRateTimeIndex_ = runTime_.timeIndex();
    }
    else
    {
        relaxPressureShearRate();
    }
    updatePressure();

    const scalar residualAlpha = phase_.residualAlpha().value();
    auto viscosity = [&](scalar gammaDot, scalar p, scalar alpha)
    {
        return granular::kinematicViscosity
        (
            gammaDot, p, material_.solidDensity*max(alpha, residualAlpha),
            material_, constants_, regularisation_,
            wellPosed_ ? &wellPosedForm_ : nullptr, continuumPressure_
        );
    };
    forAll(nut_, celli)
    {
        nut_[celli] = viscosity(shearRate_[celli], ps_[celli], alpha_[celli]);
    }
    volScalarField::Boundary& nutBf = nut_.boundaryFieldRef();
    forAll(nutBf, patchi)
    {
        if (nutBf[patchi].coupled())
        {
            continue;
        }
        const scalarField& gammaDotp = shearRate_.boundaryField()[patchi];
        const scalarField& pp = ps_.boundaryField()[patchi];
        const scalarField& alphap = alpha_.boundaryField()[patchi];
        scalarField& nutp = nutBf[patchi];
        forAll(nutp, facei)
        {
            nutp[facei] = viscosity(gammaDotp[facei], pp[facei], alphap[facei]);
        }
    }
    nut_.correctBoundaryConditions();

    updateDiagnostics();

    if (!setUpChecked_ && runTime_.timeIndex() > runTime_.startTimeIndex())
    {
        checkSetUp();
    }
}


// ************************************************************************* //
