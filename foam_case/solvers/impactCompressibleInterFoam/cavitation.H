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
    - at the start of a step each cell's water mass alpha1 rho1 is kept;
      after the alpha equation the water's mass flux of the step (its
      volume flux alphaPhi1 times the face density, the water part of the
      rhoPhi that the momentum and energy equations carry) gives the mass
      each cell must hold at the end of it;
    - before the pressure equation (after the thermo's update) the water's
      density and compressibility are set from the branch where p < p_v, so
      the pressure equation solves continuity with the branch's psi;
    - the pressure equation runs unclipped in the water's cells; after it,
      in each water cell (alpha >= alphaWater) that is on the branch or was
      at the start of the step, the density is that mass over the water's
      volume and the pressure the branch's inverse of it: the density follows
      continuity and the pressure follows the density;
    - the interface's and the air's cells keep the case's floor pMin inside
      the pressure equation, as Debian's solver has it in every cell; in an
      interface cell held at it the water's density is that of pMin, so the
      water's volume fraction is its mass over that density and the gas
      (air and vapour) fills the rest: the void a cavity opens at the
      interface, where Debian's solver instead fills it with created water.
    Water mass over 0-0.01 s with the floor on (measured): the coarse impact
    (0.025 m cells) -0.025 %, the paper's scene (c0 = 1400, 0.01 m cells)
    -0.019 %; the clipped solver +1.25 % and +1.67 %. The density update of
    the pressure equation alone (rho += psi dp, the previous step's fluxes)
    lost 0.44 % of the coarse impact's water in the branch's cells, and the
    interface's cells at pMin created 0.20 %: the two corrections above. What
    is left is the liquid's cells (-0.027 %), left to the unchanged solver.
    alphaWater is 0.99: with the pressure equation's density update alone
    (before the mass closure above) the branch in the interface's cells as well
    (alphaWater 0.5) lost 22 % of the water and 0.01 failed, since the alpha
    equation takes the phases' compressibility source dgdt one step late,
    and a water phase a million times softer than the liquid makes that lag
    large.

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
    label interface_ = 0;       // interface cells at pMinAir, water volume from mass
    scalarField mass_;          // the water's mass per unit volume each cell must hold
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
    label interface() const { return interface_; }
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

    // At the start of a time step: the water's mass in each cell.
    void startStep(const volScalarField& alpha1, const volScalarField& rho1)
    {
        if (!on_) return;
        mass_ = alpha1.primitiveField()*rho1.primitiveField();
    }

    // After the alpha equation: the water's mass flux of this step, the
    // flux the momentum and energy equations carry (rhoPhi's water part),
    // and from it the mass each cell must hold at the end of the step.
    void massFlux
    (
        const surfaceScalarField& alphaPhi1,
        const volScalarField& rho1
    )
    {
        if (!on_) return;
        const scalar dt = rho1.mesh().time().deltaTValue();
        mass_ -= dt*fvc::div(alphaPhi1*fvc::interpolate(rho1))().primitiveField();
    }

    // After a pressure corrector (run with floor() as its pMin), the water
    // keeps the mass its flux gives each cell:
    // - in a water cell (alpha >= alphaWater) on the branch, or on it at the
    //   start of the step, the density is that mass over the cell's water
    //   volume, and the pressure the branch's (or the liquid's) inverse of
    //   that density;
    // - in an interface cell the pressure equation floored at pMinAir, the
    //   water is at that pressure and its density held, so the water's
    //   volume fraction is that mass over that density; the gas takes the
    //   rest of the cell (the void a cavity opens at the interface);
    // then the mixture density, p_rgh from p, and p's boundary values.
    void correctPressure
    (
        volScalarField& p,
        volScalarField& p_rgh,
        volScalarField& rho,
        const volScalarField& gh,
        volScalarField& alpha1,
        volScalarField& alpha2,
        const scalar pMinAir,
        rhoThermo& water,
        rhoThermo& air
    )
    {
        if (!on_) return;
        scalarField& rho1 = water.rho().primitiveFieldRef();
        const scalarField& rho2 = air.rho().primitiveField();
        scalarField& psi1 =
            const_cast<volScalarField&>(water.psi()).primitiveFieldRef();
        scalarField& pc = p.primitiveFieldRef();
        scalarField& a1 = alpha1.primitiveFieldRef();
        scalarField& a2 = alpha2.primitiveFieldRef();
        scalarField& rhoc = rho.primitiveFieldRef();
        cells_ = 0;
        floored_ = 0;
        interface_ = 0;
        rhoMin_ = GREAT;
        forAll(pc, i)
        {
            if (a1[i] < alphaWater_)
            {
                if (pc[i] <= pMinAir*(1 + SMALL) && a1[i] > 0)
                {
                    a1[i] = min(max(mass_[i]/rho1[i], scalar(0)), scalar(1));
                    a2[i] = 1 - a1[i];
                    rhoc[i] = a1[i]*rho1[i] + a2[i]*rho2[i];
                    ++interface_;
                }
                continue;
            }
            if (pc[i] >= pVapour_ && !branch_[i] && rho1[i] >= rhoSat_[i])
            {
                continue;
            }
            rho1[i] = mass_[i]/a1[i];
            if (rho1[i] < rhoSat_[i])
            {
                pc[i] = pVapour_*rho1[i]/rhoSat_[i];
                if (pc[i] < pFloor_)
                {
                    // (no water left to speak of: the floor's density, the
                    // one place the closure gives up mass; counted)
                    pc[i] = pFloor_;
                    rho1[i] = rhoSat_[i]*pFloor_/pVapour_;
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
            rhoc[i] = a1[i]*rho1[i] + a2[i]*rho2[i];
        }
        alpha1.correctBoundaryConditions();
        alpha2.correctBoundaryConditions();
        p_rgh.primitiveFieldRef() = pc - rhoc*gh.primitiveField();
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
