/*---------------------------------------------------------------------------*\
  soilFoam - CFD-DEM for soils: OpenFOAM (fluid) + LIGGGHTS (particles)
-------------------------------------------------------------------------------
Application
    soilFoam

Description
    Locally averaged incompressible Navier-Stokes equations with porosity n,
    coupled in-process to LIGGGHTS through the fix couple/soil:

        dn/dt + div(n U) = 0
        d(n U)/dt + div(n U U) - div(nu_e grad U) = -c grad p + S/rho

    with c = n (model A) or 1 (model B), p the pressure less its hydrostatic
    part (kinematic), and S the particle momentum source, implicit in U:
        S = -F_p/V - K (U - U_n),
    F_p the interval-averaged drag on the particles of a cell, K = sum beta/V.

    One CFD step per sub-cycle of `every` DEM steps:
        1. LIGGGHTS advances `every` steps with the fluid frozen at t_n;
        2. particles -> cells: porosity, drag, K (adapter: locate, void fraction);
        3. PIMPLE solve to t_n+1 (outer iterations on request);
        4. cells -> particles: U (from the face fluxes), n, grad p for the next
           sub-cycle.

Usage
    soilFoam [-case dir]            serial
    mpirun -np N soilFoam -parallel after decomposePar

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "pimpleControl.H"
#include "boundaryBalance.H"
#include "caseChecks.H"
#include "couplingFatal.H"
#include "demCoupling.H"
#include "meshChecks.H"
#include "progressLine.H"
#include "soilcfd/errors.hpp"

#include <cstdio>
#include <cstdlib>
#include <unistd.h>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "CFD-DEM for soils: locally averaged Navier-Stokes with porosity,"
        " coupled in-process to LIGGGHTS (fix couple/soil)"
    );

    #include "checkArguments.H"
    #include "setRootCase.H"
    #include "initMPI.H"
    #include "checkTimeControls.H"
    #include "createTime.H"
    #include "checkRunLength.H"
    #include "checkStartTime.H"
    #include "createMesh.H"
    warnNonOrthogonalMesh(mesh);

    pimpleControl pimple(mesh);
    // Continuity over the whole mesh after each pressure solve (boundaryBalance.H): a
    // consistent case meets it to the solver's tolerance
    const scalar boundaryBalanceTolerance = 1e-3;

    #include "createFields.H"
    checkOverspecifiedPatches(U, p);
    coupling.setFirstTimeStep(runTime);
    coupling.warnTimesBetweenSteps(runTime);

    Info<< "\nStarting time loop\n" << endl;
    progress.begin();

    while (runTime.run())
    {
        ++runTime;

        // 1-2. DEM sub-cycle, then particles -> cells
        coupling.evolve(porosity, particleForce, Ksl);

        // 3. fluid
        {
            soilcfd::Timers::Scope cfd(coupling.timers(), soilcfd::Phase::CFD);
            while (pimple.loop())
            {
                #include "UEqn.H"
                while (pimple.correct())
                {
                    #include "pEqn.H"
                }
            }
        }

        // 4. cells -> particles
        coupling.sampleFluid(phi, porosity, p);

        // 5. rates and guards; the next CFD step (adaptive coupling)
        coupling.control(runTime, U, porosity, p);

        {
            soilcfd::Timers::Scope out(coupling.timers(), soilcfd::Phase::Output);
            // Fields first, then the DEM state: a time directory is a restart
            // point once both are there.
            runTime.write();
            if (runTime.writeTime())
            {
                coupling.writeRestart();
            }
        }
        progress.update(runTime, coupling.particlesInFluid());
    }

    coupling.finish(progress.wallSeconds());

    Info<< "End\n" << endl;

    #include "finaliseMPI.H"
    return 0;
}

// ************************************************************************* //
