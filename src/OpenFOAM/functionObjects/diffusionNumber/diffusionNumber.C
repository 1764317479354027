#include "diffusionNumber.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "fvcGrad.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
// The registered field 'fieldName' of the entry 'entry'; a fatal error naming
// both, and the fields of that type there are, if absent.
template<class FieldType>
const FieldType& namedField
(
    const Foam::fvMesh& mesh,
    const Foam::functionObject& owner,
    const Foam::word& fieldName,
    const char* entry,
    const char* what
)
{
    const FieldType* fieldPtr = mesh.findObject<FieldType>(fieldName);
    if (!fieldPtr)
    {
        FatalErrorInFunction
            << owner.type() << " " << owner.name() << ": no " << what
            << " field '" << fieldName << "' (entry '" << entry
            << "'); registered " << FieldType::typeName << "s: "
            << mesh.sortedNames<FieldType>() << Foam::exit(Foam::FatalError);
    }
    return *fieldPtr;
}
}


// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

bool Foam::functionObjects::diffusionNumberObject::hasViscosity() const
{
    return mesh_.foundObject<volScalarField>(nuName_);
}


const Foam::volScalarField&
Foam::functionObjects::diffusionNumberObject::viscosity() const
{
    return namedField<volScalarField>(mesh_, *this, nuName_, "nu", "viscosity");
}


Foam::tmp<Foam::volScalarField>
Foam::functionObjects::diffusionNumberObject::shearRate() const
{
    const volVectorField& U =
        namedField<volVectorField>(mesh_, *this, UName_, "U", "velocity");
    // 2|D| = sqrt(2) |symm(grad U)|, the shear rate of the viscosity models
    return sqrt(2.0)*mag(symm(fvc::grad(U)));
}


Foam::scalar Foam::functionObjects::diffusionNumberObject::maxDiffusionRate() const
{
    const volScalarField& nuField = viscosity();
    const scalarField& nu = nuField.primitiveField();
    const labelUList& owner = mesh_.owner();
    const labelUList& neighbour = mesh_.neighbour();
    const scalarField& deltaCoeffs = mesh_.deltaCoeffs().primitiveField();

    // Shear rates of the cells, and the least that counts (0: every face).
    tmp<volScalarField> tshearRate;
    scalar leastShearRate = 0;
    if (shearRateFraction_ > 0)
    {
        tshearRate = shearRate();
        tshearRate.ref().correctBoundaryConditions();  // processor neighbours' rates
        leastShearRate = shearRateFraction_*gMax(tshearRate().primitiveField());
    }
    // A face counts unless one of its cells shears more slowly than that.
    auto counts = [leastShearRate](const scalar rateA, const scalar rateB)
    {
        return leastShearRate == 0 || min(rateA, rateB) >= leastShearRate;
    };

    scalar rate = 0;
    forAll(owner, facei)
    {
        if
        (
            leastShearRate == 0
         || counts(tshearRate()[owner[facei]], tshearRate()[neighbour[facei]])
        )
        {
            const scalar nuFace = max(nu[owner[facei]], nu[neighbour[facei]]);
            rate = max(rate, nuFace*sqr(deltaCoeffs[facei]));
        }
    }
    // Faces between processors count once from each side: as internal faces.
    const volScalarField::Boundary& nuBf = nuField.boundaryField();
    forAll(nuBf, patchi)
    {
        if (nuBf[patchi].coupled())
        {
            const scalarField nuNbr(nuBf[patchi].patchNeighbourField());
            const scalarField nuOwn(nuBf[patchi].patchInternalField());
            const scalarField& dc = mesh_.deltaCoeffs().boundaryField()[patchi];
            scalarField rateOwn(dc.size(), 0), rateNbr(dc.size(), 0);
            if (leastShearRate > 0)
            {
                rateOwn = tshearRate().boundaryField()[patchi].patchInternalField();
                rateNbr = tshearRate().boundaryField()[patchi].patchNeighbourField();
            }
            forAll(dc, i)
            {
                if (counts(rateOwn[i], rateNbr[i]))
                {
                    rate = max(rate, max(nuOwn[i], nuNbr[i])*sqr(dc[i]));
                }
            }
        }
    }
    return returnReduce(rate, maxOp<scalar>());
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::diffusionNumberObject::diffusionNumberObject
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    nuName_(),
    UName_("U"),
    shearRateFraction_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::diffusionNumberObject::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    nuName_ = dict.get<word>("nu");
    UName_ = dict.lookupOrDefault<word>("U", "U");
    shearRateFraction_ = dict.lookupOrDefault<scalar>("shearRateFraction", 0);
    if (!(shearRateFraction_ >= 0 && shearRateFraction_ < 1))
    {
        FatalIOErrorInFunction(dict)
            << type() << " " << name() << ": shearRateFraction = "
            << shearRateFraction_ << " is out of range: it must be in [0, 1)"
            << exit(FatalIOError);
    }
    return true;
}


bool Foam::functionObjects::diffusionNumberObject::execute()
{
    viscosity();
    if (shearRateFraction_ > 0)
    {
        shearRate();  // a wrong 'U' stops here
    }
    return true;
}


bool Foam::functionObjects::diffusionNumberObject::write()
{
    return true;
}


// ************************************************************************* //
