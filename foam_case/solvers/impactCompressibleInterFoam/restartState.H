/*---------------------------------------------------------------------------*\
    impactCompressibleInterFoam: the state a restart needs beyond the fields
    compressibleInterFoam writes.

    A step of the solver starts from more than U, p_rgh, p, T, alpha and
    phi: dgdt (the phases' compressibility source in the alpha equation, the
    last pressure corrector's), and each phase's density as the pressure
    equation left it (rho += psi dp, which the alpha equation and the mixture
    density use before the thermo is next updated; a restart would take the
    equation of state's instead). Both are written beside the fields at each
    write time (dgdt, rhoState.water, rhoState.air) and read back when
    present. The old-time copies of the fields the first step's ddt terms use
    are then taken at once from the read state, as the straight run keeps
    them, instead of lazily part-way through the first step. Together with a
    write precision that round-trips doubles (17 digits) a restarted run
    repeats the straight one.
\*---------------------------------------------------------------------------*/
#ifndef impactRestartState_H
#define impactRestartState_H

#include "fvCFD.H"
#include "rhoThermo.H"

namespace Foam
{
namespace impact
{

class restartState
{
    static word stateName(const rhoThermo& thermo)
    {
        return thermo.phasePropertyName("rhoState");
    }

    // Read name at the start time into field (internal and boundary values)
    // when the file is there; true if read.
    static bool readInto(volScalarField& field, const word& name)
    {
        const fvMesh& mesh = field.mesh();
        IOobject io(name, mesh.time().timeName(), mesh, IOobject::MUST_READ, IOobject::NO_WRITE);
        if (!io.typeHeaderOk<volScalarField>(true))
        {
            return false;
        }
        const volScalarField stored(io, mesh);
        field.primitiveFieldRef() = stored.primitiveField();
        volScalarField::Boundary& b = field.boundaryFieldRef();
        forAll(b, patchi)
        {
            b[patchi] == stored.boundaryField()[patchi];
        }
        return true;
    }

    static void writeAs(const volScalarField& field, const word& name)
    {
        volScalarField out
        (
            IOobject(name, field.mesh().time().timeName(), field.mesh(), IOobject::NO_READ, IOobject::NO_WRITE),
            field
        );
        out.write();
    }

public:
    // At start-up, after the fields are made: the stored state where a
    // previous run wrote it. Returns whether it was a restart.
    static bool read(volScalarField& dgdt, rhoThermo& water, rhoThermo& air)
    {
        const bool d = readInto(dgdt, "dgdt");
        const bool w = readInto(water.rho(), stateName(water));
        const bool a = readInto(air.rho(), stateName(air));
        if (d && w && a)
        {
            Info<< "Restart: dgdt and the phases' densities read from time "
                << dgdt.mesh().time().timeName() << nl << endl;
            return true;
        }
        if (d || w || a)
        {
            FatalErrorInFunction
                << "time " << dgdt.mesh().time().timeName()
                << " holds only part of the restart state (dgdt, "
                << stateName(water) << ", " << stateName(air) << ")"
                << exit(FatalError);
        }
        return false;
    }

    // At each write time, after runTime.write().
    static void write(const volScalarField& dgdt, const rhoThermo& water, const rhoThermo& air)
    {
        if (!dgdt.mesh().time().writeTime())
        {
            return;
        }
        writeAs(dgdt, "dgdt");
        writeAs(water.rho(), stateName(water));
        writeAs(air.rho(), stateName(air));
    }
};

} // namespace impact
} // namespace Foam

#endif
