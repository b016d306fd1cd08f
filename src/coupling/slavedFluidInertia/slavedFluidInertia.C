/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "slavedFluidInertia.H"
#include "binaryState.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::coupling::slavedFluidInertia::beforeParticles
(
    const labelUList& id,
    const vectorField& v,
    const vectorField& omega,
    const scalarField& volume,
    const scalarField& moment,
    const scalar rhoF,
    const scalar dx,
    const scalar dt,
    vectorField& force,
    vectorField& torque,
    scalarField& addedMass,
    scalarField& addedInertia
)
{
    const label n = id.size();
    if (pendingP_.size() != n)
    {
        pendingP_.setSize(n, Zero);
        pendingL_.setSize(n, Zero);
    }
    M_.setSize(n);
    J_.setSize(n);
    v0_.setSize(n);
    omega0_.setSize(n);
    addedMass.setSize(n);
    addedInertia.setSize(n);

    const scalar dx3 = dx*dx*dx;
    for (label i = 0; i < n; ++i)
    {
        const label k = id[i];
        force[i] += pendingP_[k]/dt;
        torque[i] += pendingL_[k]/dt;

        addedMass[i] = M_[k] = rhoF*volume[i]*dx3;
        addedInertia[i] = J_[k] = 2.0/3.0*rhoF*moment[i]*dx3*dx*dx;
        v0_[k] = v[i];
        omega0_[k] = omega[i];
    }
}


void Foam::coupling::slavedFluidInertia::afterParticles
(
    const labelUList& id,
    const vectorField& v,
    const vectorField& omega
)
{
    forAll(id, i)
    {
        const label k = id[i];
        pendingP_[k] = M_[k]*(v[i] - v0_[k]);
        pendingL_[k] = J_[k]*(omega[i] - omega0_[k]);
    }
}


Foam::vector Foam::coupling::slavedFluidInertia::outstanding() const
{
    vector P(Zero);
    for (const vector& p : pendingP_)
    {
        P += p;
    }
    return P;
}


void Foam::coupling::slavedFluidInertia::write(Ostream& os) const
{
    os.writeEntry("nParticles", pendingP_.size());
    binaryState::writeBlock(os, "pendingMomentum", pendingP_.cdata(), pendingP_.size());
    binaryState::writeBlock(os, "pendingAngularMomentum", pendingL_.cdata(), pendingL_.size());
}


void Foam::coupling::slavedFluidInertia::read(Istream& is)
{
    const label n = binaryState::readEntry<label>(is, "nParticles");
    pendingP_.setSize(n);
    pendingL_.setSize(n);
    binaryState::readBlock(is, "pendingMomentum", pendingP_.data(), n);
    binaryState::readBlock(is, "pendingAngularMomentum", pendingL_.data(), n);
}


// ************************************************************************* //
