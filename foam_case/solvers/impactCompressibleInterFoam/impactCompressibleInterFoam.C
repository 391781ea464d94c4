/*---------------------------------------------------------------------------*\
Application
    impactCompressibleInterFoam

Description
    The impact suite's compressible two-phase solver: OpenFOAM v1912's
    compressibleInterFoam, built from Debian's source package of the
    installed version against the installed libraries, with two additions.

    - Cavitation that keeps the water's mass (cavitation.H), chosen by
      constant/cavitationProperties; with model none every step is
      compressibleInterFoam's, operation for operation.
    - Exact restarts (restartState.H): dgdt and the phases' densities written
      at each write time and read back, the old-time copies taken from the
      read state.

    The equations (UEqn.H, TEqn.H, pEqn.H, the alpha equation, createFields.H)
    are the Debian source's own files, included from its solver folder; only
    this time loop and the two headers are the suite's.
\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "CMULES.H"
#include "EulerDdtScheme.H"
#include "localEulerDdtScheme.H"
#include "CrankNicolsonDdtScheme.H"
#include "subCycle.H"
#include "compressibleInterPhaseTransportModel.H"
#include "pimpleControl.H"
#include "fvOptions.H"
#include "fvcSmooth.H"

#include "cavitation.H"
#include "restartState.H"

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "compressibleInterFoam with mass-conserving cavitation and exact"
        " restarts (the impact suite's solver)"
    );

    #include "postProcess.H"

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "createControl.H"
    #include "createTimeControls.H"
    #include "createFields.H"

    volScalarField& p = mixture.p();
    volScalarField& T = mixture.T();
    const volScalarField& psi1 = mixture.thermo1().psi();
    const volScalarField& psi2 = mixture.thermo2().psi();

    impact::cavitation cavitation(mesh);
    // The case's pMin floors the air; the water's pressure comes from its
    // density (cavitation.H).
    const scalar pMinAir = pMin.value();

    if
    (
        impact::restartState::read
        (
            dgdt, mixture.thermo1(), mixture.thermo2()
        )
    )
    {
        // The old times the first step's ddt terms take, as the straight
        // run holds them at this time (rho was read from its own file).
        U.oldTime(); phi.oldTime(); p_rgh.oldTime(); p.oldTime(); T.oldTime();
        alpha1.oldTime(); alpha2.oldTime(); rho.oldTime(); K.oldTime();
        mixture.thermo1().rho().oldTime(); mixture.thermo2().rho().oldTime();
    }

    if (!LTS)
    {
        #include "readTimeControls.H"
        #include "CourantNo.H"
        #include "setInitialDeltaT.H"
    }

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        #include "readTimeControls.H"

        if (LTS)
        {
            #include "setRDeltaT.H"
        }
        else
        {
            #include "CourantNo.H"
            #include "alphaCourantNo.H"
            #include "setDeltaT.H"
        }

        ++runTime;

        Info<< "Time = " << runTime.timeName() << nl << endl;

        cavitation.startStep(alpha1, mixture.thermo1().rho());
        while (pimple.loop())
        {
            #include "alphaControls.H"
            #include "compressibleAlphaEqnSubCycle.H"
            cavitation.massFlux(alphaPhi1, mixture.thermo1().rho());

            turbulence.correctPhasePhi();

            #include "UEqn.H"
            volScalarField divUp("divUp", fvc::div(fvc::absolute(phi, U), p));
            #include "TEqn.H"
            cavitation.correctThermo(p, alpha1, pMinAir, mixture.thermo1());

            while (pimple.correct())
            {
                if (cavitation.on())
                {
                    // pEqn.H's floor pMin, per cell (it shadows the scalar)
                    const volScalarField& pMin = cavitation.floor();
                    #include "pEqn.H"
                    cavitation.correctPressure
                    (
                        p, p_rgh, rho, gh, alpha1, alpha2, pMinAir,
                        mixture.thermo1(), mixture.thermo2()
                    );
                }
                else
                {
                    #include "pEqn.H"
                }
            }

            if (pimple.turbCorr())
            {
                turbulence.correct();
            }
        }

        if (cavitation.on())
        {
            Info<< "Cavitation: "
                << returnReduce(cavitation.cells(), sumOp<label>())
                << " water cells below pVapour, "
                << returnReduce(cavitation.floored(), sumOp<label>())
                << " at pFloor, lowest density "
                << returnReduce(cavitation.rhoMin(), minOp<scalar>())
                << ", " << returnReduce(cavitation.interface(), sumOp<label>())
                << " interface cells at pMin" << endl;
        }

        runTime.write();
        impact::restartState::write(dgdt, mixture.thermo1(), mixture.thermo2());

        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;

    return 0;
}
