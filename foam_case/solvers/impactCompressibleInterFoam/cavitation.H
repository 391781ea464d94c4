/*---------------------------------------------------------------------------*\
    impactCompressibleInterFoam: the suite's compressible two-phase solver.

    Cavitation that keeps the water's mass: a homogeneous-equilibrium branch
    of the water's equation of state below the vapour pressure.

    Above p_v the water is the case's perfectFluid, rho = rho0' + psi p.
    Below it the liquid-vapour mixture's density runs linearly from the
    saturated liquid's at p_v to nothing at p = 0:

        rho(p) = rho_sat p / p_v,     rho_sat = rho0' + psi p_v,

    a compressibility rho_sat / p_v (0.43 s^2/m^2 for water at 2340 Pa, a
    mixture sound speed of 1.5 m/s, the order of the homogeneous-equilibrium
    sound speed of a water-vapour mixture at that pressure), so a cavity
    opens at a pressure between 0 and p_v and the vapour fraction is
    1 - rho / rho_sat (the vapour's own 0.017 kg/m^3 is neglected).

    How it enters the solver:
    - before the pressure equation (after the thermo's update) the water's
      density and compressibility are set from the branch where p < p_v, so
      the pressure equation solves continuity with the branch's psi;
    - the pressure equation runs unclipped in the water's cells, and its
      density update, rho += psi dp, is continuity's density;
    - after it, in each water cell (alpha >= alphaWater) that is on the
      branch or was at the start of the step, the pressure is the branch's
      inverse of that density: the density stays what continuity made it
      and the pressure follows it. The other cells, the interface's and the
      air's, keep the case's floor pMin inside the pressure equation, as
      Debian's solver does in every cell.
    alphaWater is 0.99: on the coarse impact to 10 ms the branch in the
    interface's cells as well (alphaWater 0.5) lost 22 % of the water and
    0.01 failed, since the alpha equation takes the phases' compressibility
    source dgdt one step late, and a water phase a million times softer
    than the liquid makes that lag large; at 0.99 the water mass changed by
    -0.31 %, against +1.25 % for the clipped solver.
    The clipped solver instead holds rho at rho(pMin) while the flux keeps
    the expansion: water is created in every clipped cell.

    Chosen by constant/cavitationProperties: model none (Debian's solver,
    bit for bit) or barotropic with pVapour.
\*---------------------------------------------------------------------------*/
#ifndef impactCavitation_H
#define impactCavitation_H

#include "fvCFD.H"
#include "rhoThermo.H"

namespace Foam
{
namespace impact
{

class cavitation
{
    bool on_ = false;
    scalar pVapour_ = 0;
    scalar alphaWater_ = 0.99;  // a cell is the water's at alpha.water >= this
    scalar pFloor_ = 1;         // the lowest pressure of a water cell [Pa]
    scalarField psiLiquid_;     // the liquid's compressibility, this step
    scalarField rhoSat_;        // the liquid's density at pVapour, this step
    boolList branch_;           // on the branch at the start of the step
    label cells_ = 0;           // water cells on the branch after the step
    label floored_ = 0;         // of them, cells at pFloor
    scalar rhoMin_ = GREAT;     // the lowest water density there
    autoPtr<volScalarField> floor_;  // the pressure equation's floor, per cell

public:
    explicit cavitation(const fvMesh& mesh)
    {
        IOdictionary dict
        (
            IOobject
            (
                "cavitationProperties",
                mesh.time().constant(),
                mesh,
                IOobject::READ_IF_PRESENT,
                IOobject::NO_WRITE
            )
        );
        const word model = dict.lookupOrDefault<word>("model", "none");
        if (model == "barotropic")
        {
            on_ = true;
            pVapour_ = readScalar(dict.lookup("pVapour"));
            alphaWater_ = dict.lookupOrDefault<scalar>("alphaWater", 0.99);
            pFloor_ = dict.lookupOrDefault<scalar>("pFloor", 1.0);
            if (pVapour_ <= 0 || pFloor_ <= 0 || pFloor_ >= pVapour_)
            {
                FatalIOErrorInFunction(dict)
                    << "pVapour " << pVapour_ << " Pa and pFloor " << pFloor_
                    << " Pa: expected 0 < pFloor < pVapour" << exit(FatalIOError);
            }
            if (alphaWater_ <= 0 || alphaWater_ > 1)
            {
                FatalIOErrorInFunction(dict)
                    << "alphaWater " << alphaWater_
                    << ": expected 0 < alphaWater <= 1" << exit(FatalIOError);
            }
            floor_.reset
            (
                new volScalarField
                (
                    IOobject("pFloorCavitation", mesh.time().timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
                    mesh,
                    dimensionedScalar("pFloor", dimPressure, pFloor_)
                )
            );
            psiLiquid_.setSize(mesh.nCells(), 0);
            rhoSat_.setSize(mesh.nCells(), 0);
            branch_.setSize(mesh.nCells(), false);
            Info<< "Cavitation: the barotropic branch below pVapour " << pVapour_
                << " Pa in cells with alpha.water >= " << alphaWater_ << nl << endl;
        }
        else if (model != "none")
        {
            FatalIOErrorInFunction(dict)
                << "unknown cavitation model " << model
                << " (expected none or barotropic)" << exit(FatalIOError);
        }
    }

    bool on() const { return on_; }
    label cells() const { return cells_; }
    label floored() const { return floored_; }
    scalar rhoMin() const { return rhoMin_; }

    // The floor the pressure equation clips p at (its pMin): the case's
    // pMin in the air's cells, none in the water's (their pressure comes from
    // their density, after the equation), pFloor on the boundary.
    const volScalarField& floor() const { return floor_(); }

    // After the thermo's update, which left the liquid's rho and psi at p in
    // every cell: keep those for the step, put the branch's rho and psi
    // where p < pVapour, and the pressure equation's floor per cell.
    void correctThermo
    (
        const volScalarField& p,
        const volScalarField& alpha1,
        const scalar pMinAir,
        rhoThermo& water
    )
    {
        if (!on_) return;
        scalarField& f = floor_->primitiveFieldRef();
        forAll(f, i)
        {
            f[i] = alpha1[i] < alphaWater_ ? pMinAir : -GREAT;
        }
        scalarField& rho = water.rho().primitiveFieldRef();
        scalarField& psi =
            const_cast<volScalarField&>(water.psi()).primitiveFieldRef();
        forAll(p, i)
        {
            psiLiquid_[i] = psi[i];
            rhoSat_[i] = rho[i] + psi[i]*(pVapour_ - p[i]);
            branch_[i] = p[i] < pVapour_;
            if (branch_[i])
            {
                rho[i] = rhoSat_[i]*p[i]/pVapour_;
                psi[i] = rhoSat_[i]/pVapour_;
            }
        }
    }

    // After a pressure corrector (run with floor() as its pMin): in the
    // water cells on the branch, or on it at the start of the step, the
    // pressure of the density continuity gave (the thermo's rho, left as it
    // is) and the water's psi of the branch each cell is now on, for the
    // next corrector; p_rgh from p, and p's boundary values from p_rgh's.
    void correctPressure
    (
        volScalarField& p,
        volScalarField& p_rgh,
        const volScalarField& rho,
        const volScalarField& gh,
        const volScalarField& alpha1,
        rhoThermo& water
    )
    {
        if (!on_) return;
        const scalarField& rho1 = water.rho().primitiveField();
        scalarField& psi1 =
            const_cast<volScalarField&>(water.psi()).primitiveFieldRef();
        scalarField& pc = p.primitiveFieldRef();
        cells_ = 0;
        floored_ = 0;
        rhoMin_ = GREAT;
        forAll(pc, i)
        {
            if (alpha1[i] < alphaWater_)
            {
                continue;   // floored at pMinAir in the pressure equation
            }
            if (pc[i] >= pVapour_ && !branch_[i] && rho1[i] >= rhoSat_[i])
            {
                continue;
            }
            if (rho1[i] < rhoSat_[i])
            {
                pc[i] = pVapour_*rho1[i]/rhoSat_[i];
                if (pc[i] < pFloor_)
                {
                    pc[i] = pFloor_;
                    ++floored_;
                }
                psi1[i] = rhoSat_[i]/pVapour_;
                rhoMin_ = min(rhoMin_, rho1[i]);
                ++cells_;
            }
            else
            {
                pc[i] = pVapour_ + (rho1[i] - rhoSat_[i])/psiLiquid_[i];
                psi1[i] = psiLiquid_[i];
            }
        }
        p_rgh.primitiveFieldRef() = pc - rho.primitiveField()*gh.primitiveField();
        p_rgh.correctBoundaryConditions();
        volScalarField::Boundary& pb = p.boundaryFieldRef();
        forAll(pb, patchi)
        {
            pb[patchi] ==
                max
                (
                    p_rgh.boundaryField()[patchi]
                  + rho.boundaryField()[patchi]*gh.boundaryField()[patchi],
                    pFloor_
                );
        }
    }
};

} // namespace impact
} // namespace Foam

#endif
