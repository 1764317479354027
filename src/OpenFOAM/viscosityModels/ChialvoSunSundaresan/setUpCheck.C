/*---------------------------------------------------------------------------*\
    Warnings for set-ups known to fail. See setUpCheck.H; the measurements
    behind each rule are rerun by validation/stability/setUpWarnings/run.
\*---------------------------------------------------------------------------*/

#include "setUpCheck.H"
#include "fvOptions.H"
#include "functionObjectList.H"
#include "diffusionNumber.H"
#include "uniformDimensionedFields.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

// The inertial number above which a cap counts as below the flowing law.
// At nuMax = 1e-2 m2/s the stability matrix's cases give I_cap 0.025-0.044
// at their pressure (representativePressure) where they fail by the cap
// (plug channel, shear cell, silo, column collapse), and at nuMax = 1, where
// every case passes, at most 4e-4 (validation/stability/setUpWarnings). The
// chute (0.010 at 1e-2) and the pile at rest (0.025) are flagged too but
// pass: the chute flows at I = 0.14 everywhere, the pile carries no shear
// stress; the cap matters where the flow is slower than I_cap.
const scalar capInertialNumberLimit = 1e-2;

// diffusionCorrectors' shearRateFraction from which too few faces count
// (validation/stability/siloCorrectors: 1e-2 spreads the silo's rate by
// 8.3 % and 12 % at nuMax 1 and 1e2; 1e-3 and 1e-4 are right).
const scalar shearRateFractionLimit = 1e-2;

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

bool Foam::viscosityModels::setUpCheck::settings::operator==
(
    const settings& s
) const
{
    return
        algorithm == s.algorithm && predictor == s.predictor
     && pressure == s.pressure && pressureRelTol == s.pressureRelTol
     && fluxVelocity == s.fluxVelocity
     && diffusionCorrectors == s.diffusionCorrectors
     && shearRateFraction == s.shearRateFraction
     && diffusionNumberLimit == s.diffusionNumberLimit
     && pressureKnown == s.pressureKnown;
}


Foam::viscosityModels::setUpCheck::settings
Foam::viscosityModels::setUpCheck::current(const word& pName) const
{
    const fvMesh& mesh = U_.mesh();
    const dictionary& solution = mesh.solutionDict();
    settings s;

    s.algorithm = "none";
    for (const word algorithm : {"PIMPLE", "PISO", "SIMPLE"})
    {
        if (solution.isDict(algorithm))
        {
            s.algorithm = algorithm;
            s.predictor = solution.subDict(algorithm)
                .getOrDefault<bool>("momentumPredictor", true);  // the solvers' default
            break;
        }
    }

    s.pressure = mesh.foundObject<volScalarField>("p_rgh") ? "p_rgh" : pName;
    const dictionary* solvers = solution.findDict("solvers");
    const dictionary* pressureSolver =
        solvers ? solvers->findDict(s.pressure) : nullptr;  // patterns match
    s.pressureRelTol =
        pressureSolver ? pressureSolver->getOrDefault<scalar>("relTol", 0) : 0;

    const fv::options* options =
        mesh.findObject<fv::options>(fv::options::typeName);
    if (options)
    {
        const fv::optionList& list = *options;
        forAll(list, i)
        {
            s.fluxVelocity |= list[i].active() && list[i].type() == "fluxVelocity";
        }
    }

    const functionObjectList& functions = mesh.time().functionObjects();
    for (label i = 0; i < functions.size(); ++i)
    {
        const functionObject& f = functions[i];
        s.diffusionNumberLimit |= f.type() == "diffusionNumberLimit";
        if (f.type() == "diffusionCorrectors")
        {
            s.diffusionCorrectors = true;
            const auto* d =
                dynamic_cast<const functionObjects::diffusionNumberObject*>(&f);
            s.shearRateFraction = d ? d->shearRateFraction() : 0;
        }
    }
    return s;
}


Foam::scalar Foam::viscosityModels::setUpCheck::representativePressure
(
    const volScalarField& p,
    const scalar rho
) const
{
    const fvMesh& mesh = U_.mesh();
    const volScalarField* alpha = mesh.findObject<volScalarField>(alphaName_);
    const scalarField& V = mesh.V();
    scalar weightedSum = 0, weights = 0;
    forAll(p, celli)
    {
        if (p[celli] > 0)
        {
            const scalar w =
                V[celli]*(alpha ? min(max((*alpha)[celli], 0.0), 1.0) : 1.0);
            weightedSum += w*p[celli];
            weights += w;
        }
    }
    reduce(weightedSum, sumOp<scalar>());
    reduce(weights, sumOp<scalar>());
    const scalar mean = weights > 0 ? weightedSum/weights : 0;

    // The weight of the material's own height H along g, rho |g| H/2: where
    // the solver's pressure is not built up yet after a first step (the
    // column collapse's mean is 55 Pa at its second step against 368 Pa
    // hydrostatic, the silo's 208 against 1104).
    scalar hydrostatic = 0;
    const uniformDimensionedVectorField* g =
        U_.time().findObject<uniformDimensionedVectorField>("g");
    if (g && mag(g->value()) > 0)
    {
        const scalar height = materialExtent(g->value()/mag(g->value()), nullptr);
        if (height > 0)
        {
            hydrostatic = 0.5*rho*mag(g->value())*height;
        }
    }
    return max(mean, hydrostatic);
}


Foam::scalar Foam::viscosityModels::setUpCheck::materialExtent
(
    const vector& e,
    const volScalarField* p
) const
{
    const fvMesh& mesh = U_.mesh();
    const volVectorField& C = mesh.C();
    const volScalarField* alpha = mesh.findObject<volScalarField>(alphaName_);
    scalar lowest = GREAT, highest = -GREAT;
    forAll(C, celli)
    {
        if ((!p || (*p)[celli] > 0) && (!alpha || (*alpha)[celli] >= 0.5))
        {
            lowest = min(lowest, C[celli] & e);
            highest = max(highest, C[celli] & e);
        }
    }
    reduce(lowest, minOp<scalar>());
    reduce(highest, maxOp<scalar>());
    return highest - lowest;
}


Foam::scalar Foam::viscosityModels::setUpCheck::sceneLength
(
    const volScalarField& p,
    word& along
) const
{
    const fvMesh& mesh = U_.mesh();
    const uniformDimensionedVectorField* g =
        U_.time().findObject<uniformDimensionedVectorField>("g");
    List<vector> directions;
    if (g && mag(g->value()) > 0)
    {
        directions = List<vector>(1, g->value()/mag(g->value()));
        along = "along g";
    }
    else
    {
        const Vector<label>& solutionD = mesh.solutionD();
        for (direction d = 0; d < vector::nComponents; ++d)
        {
            if (solutionD[d] > 0)
            {
                vector e(Zero);
                e[d] = 1;
                directions.append(e);
            }
        }
        along = "largest extent";
    }
    scalar length = 0;
    for (const vector& e : directions)
    {
        length = max(length, materialExtent(e, &p));
    }
    return length;
}


void Foam::viscosityModels::setUpCheck::reportNonLocal
(
    const law& model,
    const volScalarField& p
) const
{
    // Where the non-local term matters. The steady 1-D reference
    // (layerFlowProfile non-local-chute against chute, A = 0.5, glass beads,
    // mu 0.5, 25 degrees: xi = 1.72 d) puts the surface velocity below the
    // local law's by 31 % at h = 10 d (L/xi 5.8), 15 % at 20 d (11.6), 10 %
    // at 30 d (17.4), 7.7 % at 40 d (23), 5.1 % at 60 d (35), 3.1 % at 100 d
    // (58): about 1.8 xi/h. So below L/xi = 40 it changes u_s by more than
    // ~5 %.
    const scalar mattersBelow = 40;
    word along;
    const scalar L = sceneLength(p, along);
    const scalar mu = model.meanStressRatio();
    const scalar xi = model.cooperativityLength(mu);
    if (!(L > 0) || !(xi > 0))
    {
        return;
    }
    const scalar hStop = model.stoppingHeight(mu);
    // With restingAmplitude the closed form at A is not the flowing
    // branch's end (a saddle-node between it and h_start): say so.
    const bool dependent = bool(model.restingCooperativityLength);
    Info<< "ChialvoSunSundaresan: non-local at t = " << U_.time().timeName()
        << ": the scene's length L = " << L
        << " m (" << along.c_str() << " of the loaded cells) is L/xi = "
        << L/xi << " cooperativity lengths (xi = " << xi
        << " m at the mean stress ratio " << mu
        << (dependent ? " in fast flow; h_stop at A alone " : "; h_stop ")
        << hStop << " m): "
        << (
               L/xi < mattersBelow
             ? "the non-local term matters (L/xi < 40: a layer's surface"
               " velocity changes by more than ~5 %, ~1.8 xi/L)"
             : "the non-local term changes little (L/xi >= 40: a layer's"
               " surface velocity by ~1.8 xi/L < 5 %); the local law may do"
           )
        << endl;
    if (dependent)
    {
        const scalar xiRest = model.restingCooperativityLength(mu);
        Info<< "    at rest (restingAmplitude): xi = " << xiRest
            << " m, L/xi = " << L/xiRest << "; a layer at rest starts above"
            << " h_start = " << model.startingHeight(mu) << " m, a flowing"
            << " one stops between the two heights (the saddle-node of"
            << " layerFlowProfile stopping --resting-amplitude)" << endl;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::viscosityModels::setUpCheck::setUpCheck
(
    const volVectorField& U,
    const word& phaseName
)
:
    U_(U),
    alphaName_(IOobject::groupName("alpha", phaseName)),
    last_(),
    checked_(false),
    meanPressure_(0),
    applying_(),
    nonLocalReportIndex_(-1)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::viscosityModels::setUpCheck::resolvedDirections() const
{
    // A direction is resolved if the cell centres differ along it by more
    // than a thousandth of the mesh's extent (a periodic column of one cell
    // across is resolved in one direction only).
    const fvMesh& mesh = U_.mesh();
    const vectorField& C = mesh.C();
    vector lo(vector::uniform(GREAT)), hi(vector::uniform(-GREAT));
    forAll(C, celli)
    {
        lo = min(lo, C[celli]);
        hi = max(hi, C[celli]);
    }
    reduce(lo, minOp<vector>());
    reduce(hi, maxOp<vector>());
    const vector span(hi - lo);
    const scalar tol = 1e-3*cmptMax(span);
    label n = 0;
    for (direction i = 0; i < vector::nComponents; ++i)
    {
        if (span[i] > tol)
        {
            ++n;
        }
    }
    return n;
}


void Foam::viscosityModels::setUpCheck::reset()
{
    checked_ = false;
    applying_.clear();
}


void Foam::viscosityModels::setUpCheck::check
(
    const law& model,
    const volScalarField& p
)
{
    const Time& time = U_.time();
    if (time.timeIndex() <= time.startTimeIndex())
    {
        return;  // before the time loop: no fvOptions or function objects yet
    }
    // The pressure after a first solve (the initial field may be anything).
    if (meanPressure_ <= 0 && time.timeIndex() > time.startTimeIndex() + 1)
    {
        meanPressure_ = representativePressure(p, model.rho);
    }
    // At every write time (the state's stress ratio: at the first steps
    // interFoam's grains carry no pressure yet and a released layer is far
    // from its steady state), once per time step.
    if
    (
        model.cooperativityLength && time.writeTime()
     && time.timeIndex() > time.startTimeIndex() + 1
     && time.timeIndex() != nonLocalReportIndex_
    )
    {
        reportNonLocal(model, p);
        nonLocalReportIndex_ = time.timeIndex();
    }
    settings now = current(model.pName);
    now.pressureKnown = meanPressure_ > 0;
    if (checked_ && now == last_)
    {
        return;
    }

    // (key, risk and fix) of every rule that applies
    DynamicList<Pair<string>> warnings;
    const bool pimplePredictor = now.algorithm == "PIMPLE" && now.predictor;
    const bool stabilised =
        now.fluxVelocity || now.diffusionCorrectors || now.diffusionNumberLimit;

    // The plug channel (tests/openfoam/cases/plugChannel, 160 cells, nuMax
    // 10) in interFoam with the predictor on and no fluxVelocity: centre
    // speed 1.31 m/s against the law's 0.174, alpha 0.08-2.70 with p_rgh
    // relTol 0.01 (the defaults); 1.66 m/s, alpha 0.35-1.84 with
    // relTol 0; with fluxVelocity and relTol 0: 1.3 % (validation/stability/
    // setUpWarnings). README, robustness: the same for the paper's law and
    // HerschelBulkley, and 4 correctors or 3 outer correctors do not help;
    // the shear cell in interFoam at nuMax 1 blew up (alpha 1.27); the silo
    // with 3 correctors blows up, the column collapse does not stop.
    // diffusionCorrectors and diffusionNumberLimit also cure it (the plug
    // channel with diffusionCorrectors: 1.3 % below the law). PIMPLE only:
    // measured in interFoam; nonNewtonianIcoFoam (PISO) has no fvOptions.
    if (pimplePredictor && !stabilised)
    {
        warnings.append
        (
            Pair<string>
            (
                "predictorWithoutFluxVelocity",
                "momentumPredictor on without the fluxVelocity fvOption: a plug"
                " or static zone next to a flowing one can settle on a wrong"
                " velocity or blow up; add fluxVelocity { type fluxVelocity;"
                " fields (U); } to system/fvOptions with " + now.pressure
              + " relTol 0 (layer flows: channels, shear cells, chutes), or the"
                " diffusionCorrectors function object (outflows and deposits:"
                " silos, collapses), or set momentumPredictor off"
            )
        );
    }

    // The plug channel with fluxVelocity, the paper's law and p_rgh relTol
    // 0.01: alpha 0.56-1.63, the profile 14 % off and changing by 76 % in
    // the last 0.05 s; with relTol 0: bounded, 3.6 % (the law's kink). The
    // well-posed law with relTol 0.01 passed (1.34 %): not warned.
    if
    (
        pimplePredictor && now.fluxVelocity && model.paper
     && now.pressureRelTol > 0
    )
    {
        warnings.append
        (
            Pair<string>
            (
                "fluxVelocityLooseSolve",
                "fluxVelocity with " + now.pressure + " relTol "
              + Foam::name(now.pressureRelTol) + " and regularisation paper:"
                " the velocity rebuilt from a loosely solved corrector can"
                " oscillate (plug channel: alpha 0.56-1.63); set "
              + now.pressure + " relTol 0"
            )
        );
    }

    // The silo tutorial (2.5 mm cells) with the predictor off and
    // fluxVelocity: discharge rate 13.4 against 16.44 kg/(m s) (-18 %) with
    // the outlet on the orifice plane, 15.59 against 15.98 (-2.4 %) with the
    // fall region. fluxVelocity stabilises the predictor; without it there is
    // nothing to stabilise.
    if (now.algorithm == "PIMPLE" && !now.predictor && now.fluxVelocity)
    {
        warnings.append
        (
            Pair<string>
            (
                "fluxVelocityWithoutPredictor",
                "the fluxVelocity fvOption with momentumPredictor off: it is"
                " only needed with the predictor on, and on a coarse mesh it"
                " changes the answer (silo tutorial, 2.5 mm cells: discharge"
                " rate -18 % with the outlet at the orifice); remove it or set"
                " momentumPredictor on"
            )
        );
    }

    // Stability matrix, nuMax 1e-2: the plug channel and the shear cell
    // reproduce the capped law, which is 24.5 % and 28.2 % from the law; the
    // silo's rate falls with the fill (spread 15 %), the column collapse
    // creeps (14 mm/s in the deposit), with the predictor on and off; every
    // case passes at nuMax 1 (threshold: capInertialNumberLimit above).
    if (now.pressureKnown)
    {
        const scalar capI = model.capInertialNumber(meanPressure_);
        if (capI > capInertialNumberLimit)
        {
            warnings.append
            (
                Pair<string>
                (
                    "capBelowLaw",
                    "nuMax = " + Foam::name(model.nuMax) + " m2/s caps the law"
                    " below I_cap = " + Foam::name(capI) + " at the material's"
                    " pressure " + Foam::name(meanPressure_) + " Pa:"
                    " slower flow (static zones, plugs, deposits) is a"
                    " Newtonian fluid of viscosity nuMax and creeps (measured"
                    " at nuMax 1e-2: a plug channel and a shear cell 25-28 %"
                    " fast, a silo whose rate falls with the fill, a collapse"
                    " that does not stop); raise nuMax (10 m2/s in the"
                    " tutorials) unless the flow is everywhere far faster"
                    " than I_cap"
                )
            );
        }
    }

    // The nonLocal option with the predictor on beyond one dimension and
    // without diffusionCorrectors (validation/nonLocal/predictorOn): a flat
    // layer at rest (tests/openfoam/cases/pileAtRest, fluxVelocity) reached
    // 7 m/s within 1 s (the local model 3.8e-5 m/s; with g frozen, t0 = 1e3
    // s, it blew up as well; stable at nuMax 1, with diffusionCorrectors, or
    // with the predictor off); the column collapse with the deposit set-up
    // (fluxVelocity, capForm harmonic, pressureRelaxation 1, pMin 1)
    // reached 40 m/s within 2 ms; a 2-D periodic layer from its steady
    // state blew up after ~40 steps of 1e-4 s. Below t0 the option's nu =
    // p/(rho g) does not fall with the shear rate as the local law's does,
    // so the cap's diffusion numbers nuMax dt/dx^2 stay where the local law
    // would have yielded. The 1-D layer with the predictor on passes
    // (nonLocalChute; hard.chuteFromRest.nonLocal).
    if
    (
        pimplePredictor && model.cooperativityLength
     && !now.diffusionCorrectors && resolvedDirections() > 1
    )
    {
        warnings.append
        (
            Pair<string>
            (
                "nonLocalPredictor",
                "the nonLocal option with momentumPredictor on in a scene"
                " resolved in more than one direction: measured to blow up"
                " (a flat layer at rest with fluxVelocity: 7 m/s within 1 s;"
                " the column collapse: 40 m/s within 2 ms; a 2-D periodic"
                " layer); add the diffusionCorrectors function object or set"
                " momentumPredictor off (a 1-D layer is fine with it on)"
            )
        );
    }

    // Stability matrix, the silo with the predictor on, diffusionCorrectors
    // and shearRateFraction 1e-3: the paper's law spreads its rate by 7.0 %
    // and 6.6 % at nuMax 1 and 1e2 (with every face counted 0.07 % at 1e2;
    // the well-posed law 0.9 % and 2.4 %).
    if (now.diffusionCorrectors && now.shearRateFraction > 0 && model.paper)
    {
        warnings.append
        (
            Pair<string>
            (
                "paperShearRateFraction",
                "diffusionCorrectors with shearRateFraction "
              + Foam::name(now.shearRateFraction) + " and regularisation"
                " paper: too few correctors for the ill-posed law (silo:"
                " discharge rate spread 7 %); set shearRateFraction 0 or"
                " regularisation wellPosed"
            )
        );
    }

    if (now.diffusionCorrectors && now.shearRateFraction >= shearRateFractionLimit)
    {
        warnings.append
        (
            Pair<string>
            (
                "coarseShearRateFraction",
                "diffusionCorrectors with shearRateFraction "
              + Foam::name(now.shearRateFraction) + ": too few faces count"
                " and too few correctors are set (silo at 1e-2: discharge rate"
                " spread 8-12 %); set 1e-3 or less"
            )
        );
    }

    wordHashSet applying;
    for (const Pair<string>& w : warnings)
    {
        applying.insert(w.first());
        if (!applying_.found(w.first()))
        {
            Info<< "ChialvoSunSundaresan: warning: " << w.second().c_str()
                << endl;
        }
    }
    applying_.transfer(applying);
    last_ = now;
    checked_ = true;
}


// ************************************************************************* //
