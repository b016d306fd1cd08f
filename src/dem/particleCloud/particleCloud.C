/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "particleCloud.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

template<class T>
void reorderList(Foam::List<T>& list, const Foam::labelUList& order)
{
    Foam::List<T> old(std::move(list));
    list.setSize(order.size());
    forAll(order, i)
    {
        list[i] = old[order[i]];
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::dem::particleCloud::setSize(const label n)
{
    id.setSize(n, -1);
    radius.setSize(n, 0);
    mass.setSize(n, 0);
    invMass.setSize(n, 0);
    invInertia.setSize(n, 0);
    invMassKick.setSize(n, 0);
    invInertiaKick.setSize(n, 0);
    x.setSize(n, Zero);
    v.setSize(n, Zero);
    omega.setSize(n, Zero);
    f.setSize(n, Zero);
    torque.setSize(n, Zero);
    fExt.setSize(n, Zero);
    torqueExt.setSize(n, Zero);
}


void Foam::dem::particleCloud::setMasses(const scalar rho)
{
    forAll(radius, i)
    {
        const scalar r = radius[i];
        mass[i] = rho*(4.0/3.0)*constant::mathematical::pi*r*r*r;
        invMass[i] = 1/mass[i];
        invInertia[i] = 1/(0.4*mass[i]*r*r);
    }
    invMassKick = invMass;
    invInertiaKick = invInertia;
}


void Foam::dem::particleCloud::reorder(const labelUList& order)
{
    reorderList(id, order);
    reorderList(radius, order);
    reorderList(mass, order);
    reorderList(invMass, order);
    reorderList(invInertia, order);
    reorderList(invMassKick, order);
    reorderList(invInertiaKick, order);
    reorderList(x, order);
    reorderList(v, order);
    reorderList(omega, order);
    reorderList(f, order);
    reorderList(torque, order);
    reorderList(fExt, order);
    reorderList(torqueExt, order);
}


void Foam::dem::particleCloud::append(const particleCloud& other)
{
    auto add = [](auto& a, const auto& b)
    {
        const label n0 = a.size();
        a.setSize(n0 + b.size());
        forAll(b, k)
        {
            a[n0 + k] = b[k];
        }
    };
    add(id, other.id);
    add(radius, other.radius);
    add(mass, other.mass);
    add(invMass, other.invMass);
    add(invInertia, other.invInertia);
    add(invMassKick, other.invMassKick);
    add(invInertiaKick, other.invInertiaKick);
    add(x, other.x);
    add(v, other.v);
    add(omega, other.omega);
    add(f, other.f);
    add(torque, other.torque);
    add(fExt, other.fExt);
    add(torqueExt, other.torqueExt);
}


Foam::scalar Foam::dem::particleCloud::kineticEnergy() const
{
    scalar e = 0;
    forAll(radius, i)
    {
        e += 0.5*mass[i]*magSqr(v[i]) + 0.5/invInertia[i]*magSqr(omega[i]);
    }
    return e;
}


// ************************************************************************* //
