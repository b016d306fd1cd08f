/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::moduleFunctionObject

Description
    Base of the function objects that report on one module of type
    ModuleType: holds the module's name, read from the 'module' entry
    (default: ModuleType::typeName, the name the module has when its
    controlDict entry is named after its type), and finds the module in
    the Time registry; read() stops with the modules of that type that the
    case runs if it runs none of that name.

    Header only, so that libsolverModule links no physics library: it is
    instantiated in the function-object libraries, where ModuleType is
    complete. Derived classes add writeFile as they need it (a .dat file,
    one only outside -postProcess, or files of their own).

Usage
    In the function object's dictionary:
    \verbatim
    module      fluid;      // name of the module, in system/controlDict
    \endverbatim

    \table
        Property | Description                     | Required | Default
        module   | name of the module reported on  | no  | ModuleType::typeName
    \endtable

SourceFiles
    moduleFunctionObject.H

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_moduleFunctionObject_H
#define functionObjects_moduleFunctionObject_H

#include "timeFunctionObject.H"
#include "solverModule.H"

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                    Class moduleFunctionObject Declaration
\*---------------------------------------------------------------------------*/

template<class ModuleType>
class moduleFunctionObject
:
    public timeFunctionObject
{
    // Private Data

        //- Name of the module
        word moduleName_;


public:

    // Constructors

        //- Construct for the module of the default name (until read)
        moduleFunctionObject(const word& name, const Time& runTime)
        :
            timeFunctionObject(name, runTime),
            moduleName_(ModuleType::typeName)
        {}


    //- Destructor
    virtual ~moduleFunctionObject() = default;


    // Member Functions

        //- Name of the module
        const word& moduleName() const
        {
            return moduleName_;
        }

        //- The module (fatal error if the case does not run it)
        const ModuleType& module() const
        {
            return solverModule::lookup<ModuleType>
            (
                time_, moduleName_, name()
            );
        }

        //- Read the function object controls and 'module', and check that
        //  the case runs that module
        virtual bool read(const dictionary& dict)
        {
            timeFunctionObject::read(dict);
            moduleName_ =
                dict.getOrDefault<word>("module", ModuleType::typeName);
            module();
            return true;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
