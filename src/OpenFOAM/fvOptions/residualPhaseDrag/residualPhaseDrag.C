/*---------------------------------------------------------------------------*\
    A drag toward the continuous phase where a phase is nearly absent. See
    residualPhaseDrag.H.
\*---------------------------------------------------------------------------*/

#include "residualPhaseDrag.H"
#include "fvMatrices.H"
#include "fvmSup.H"
#include "volFields.H"
#include "addToRunTimeSelectionTable.H"
#include "velocityFieldEntry.H"

// * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * * //

namespace Foam
{
namespace fv
{
    defineTypeNameAndDebug(residualPhaseDrag, 0);

    addToRunTimeSelectionTable
    (
        option,
        residualPhaseDrag,
        dictionary
    );
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fv::residualPhaseDrag::residualPhaseDrag
(
    const word& sourceName,
    const word& modelType,
    const dictionary& dict,
    const fvMesh& mesh
)
:
    option(sourceName, modelType, dict, mesh),
    continuousVelocityName_(),
    residualAlpha_(0)
{
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::fv::residualPhaseDrag::addSup
(
    fvMatrix<vector>& eqn,
    const label fieldi
)
{
    FatalErrorInFunction
        << "fvOption " << name_ << " (residualPhaseDrag) acts on a phase's "
        << "momentum equation (twoPhaseEulerFoam); field " << eqn.psi().name()
        << " is solved without a phase fraction" << exit(FatalError);
}


void Foam::fv::residualPhaseDrag::addSup
(
    const volScalarField& rho,
    fvMatrix<vector>& eqn,
    const label fieldi
)
{
    addSup(eqn, fieldi);
}


void Foam::fv::residualPhaseDrag::addSup
(
    const volScalarField& alpha,
    const volScalarField& rho,
    fvMatrix<vector>& eqn,
    const label fieldi
)
{
    const volVectorField& U = eqn.psi();
    const volVectorField& Uc =
        mesh_.lookupObject<volVectorField>(continuousVelocityName_);
    const volScalarField::Internal c
    (
        rho()*max(residualAlpha_ - alpha(), scalar(0))/mesh_.time().deltaT()
    );
    eqn -= fvm::Sp(c, U) - c*Uc();
}


bool Foam::fv::residualPhaseDrag::read(const dictionary& dict)
{
    if (!option::read(dict))
    {
        return false;
    }
    readVelocityFieldEntry(coeffs_, fieldNames_, applied_);
    continuousVelocityName_ = coeffs_.get<word>("continuousVelocity");
    if (continuousVelocityName_ == fieldNames_[0])
    {
        FatalIOErrorInFunction(coeffs_)
            << "Entry 'continuousVelocity' = " << continuousVelocityName_
            << ": it must be another phase's velocity than 'fields' "
            << fieldNames_ << exit(FatalIOError);
    }
    residualAlpha_ = coeffs_.get<scalar>("residualAlpha");
    if (!(residualAlpha_ > 0 && residualAlpha_ <= 0.1))
    {
        FatalIOErrorInFunction(coeffs_)
            << "Entry 'residualAlpha' = " << residualAlpha_
            << ": it must be in (0, 0.1]" << exit(FatalIOError);
    }
    return true;
}


// ************************************************************************* //
