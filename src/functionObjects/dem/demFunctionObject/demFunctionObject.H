/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::demFunctionObject

Description
    Base of the function objects of the particle module: finds the module
    (type \c particles) in the Time registry, by the name given in 'module'
    (default \c particles; see moduleFunctionObject), and owns the .dat file
    postProcessing/<name>/<startTime>/<name>.dat.

    Derived classes give the header line and the values of a step; the
    base keeps their sums between writes and writes the means (the values
    since the previous line), so that executeControl and writeControl
    together set the sampling and the averaging.

SourceFiles
    demFunctionObject.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_demFunctionObject_H
#define functionObjects_demFunctionObject_H

#include "moduleFunctionObject.H"
#include "writeFile.H"
#include "scalarList.H"
#include "wordList.H"

namespace Foam
{

class demParticles;

namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                      Class demFunctionObject Declaration
\*---------------------------------------------------------------------------*/

class demFunctionObject
:
    public moduleFunctionObject<demParticles>,
    public writeFile
{
protected:

    // Protected Data

        //- Header written
        bool headerDone_;

        //- Sums of the sampled values since the last write, their count
        scalarList sum_;
        label nSum_;


    // Protected Member Functions

        //- Write the header of the .dat file
        virtual void writeFileHeader(Ostream& os) const = 0;

        //- Write the header once, then the time column
        Ostream& startLine();

        //- Add the values of one sample
        void addSample(const UList<scalar>& values);

        //- Means of the samples since the last write (sampling now if
        //  there were none); resets the sums
        scalarList takeMeans();

        //- Write a line of the means; log them with their names if asked
        void writeMeans(const wordList& names);

        //- Sample the current state (derived classes)
        virtual scalarList sample() const = 0;


public:

    //- Runtime type information
    TypeName("demFunctionObject");


    // Constructors

        demFunctionObject
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~demFunctionObject() = default;


    // Member Functions

        virtual bool read(const dictionary& dict);

        //- Add a sample of the current state
        virtual bool execute();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

#endif

// ************************************************************************* //
