/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "inputChecks.H"
#include "OStringStream.H"
#include "token.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

std::string rangeText
(
    const Foam::scalar min,
    const Foam::scalar max,
    const bool openMin
)
{
    Foam::OStringStream os;
    if (max >= Foam::GREAT)
    {
        os  << (openMin ? "> " : ">= ") << min;
    }
    else
    {
        os  << (openMin ? "(" : "[") << min << ", " << max << "]";
    }
    return os.str();
}


bool inRange
(
    const Foam::scalar v,
    const Foam::scalar min,
    const Foam::scalar max,
    const bool openMin
)
{
    return (openMin ? v > min : v >= min) && v <= max;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::inputChecks::fatal
(
    const dictionary& dict,
    const word& key,
    const std::string& message
)
{
    const entry* e = dict.findEntry(key, keyType::LITERAL);
    const fileName file(dict.topDict().name());

    FatalIOError
    (
        "",
        "",
        0,
        file,
        e ? e->startLineNumber() : dict.startLineNumber(),
        e ? e->endLineNumber() : dict.endLineNumber()
    )   << message.c_str() << nl
        << (e ? "    (entry '" + key + "' of " + dict.name() + ")"
              : "    (in " + dict.name() + ")").c_str()
        << nl << exit(FatalIOError);

    // FatalIOError exits or throws
    std::abort();
}


void Foam::inputChecks::checkListEntry
(
    const dictionary& dict,
    const word& key
)
{
    const entry* e = dict.findEntry(key, keyType::LITERAL);
    if (!e || !e->isStream() || e->stream().empty())
    {
        fatal(dict, key, "Entry '" + key + "' must be a list, e.g. (a b)");
    }
    const ITstream& is = e->stream();
    const token& t0 = is[0];
    const bool open =
        t0.isPunctuation() && t0.pToken() == token::BEGIN_LIST;
    const bool sized =
        t0.isLabel() && t0.labelToken() >= 0 && is.size() > 1
     && is[1].isPunctuation()
     && (
            is[1].pToken() == token::BEGIN_LIST
         || is[1].pToken() == token::BEGIN_BLOCK
        );
    if (!open && !sized)
    {
        OStringStream os;
        os  << "Entry '" << key << "' must be a list, e.g. (a b), not "
            << is;
        fatal(dict, key, os.str());
    }
}


std::string Foam::inputChecks::listText(const wordList& words)
{
    std::string s("(");
    forAll(words, i)
    {
        s += (i ? " " : "") + words[i];
    }
    return s + ")";
}


Foam::string Foam::inputChecks::location
(
    const dictionary& dict,
    const word& key
)
{
    const entry* e = dict.findEntry(key, keyType::LITERAL);
    OStringStream os;
    os  << dict.topDict().name() << " line "
        << (e ? e->startLineNumber() : dict.startLineNumber());
    return os.str();
}


Foam::scalar Foam::inputChecks::getScalar
(
    const dictionary& dict,
    const word& key,
    const scalar min,
    const scalar max,
    const bool openMin,
    const std::string& hint
)
{
    const scalar v = get<scalar>(dict, key, hint);

    if (!inRange(v, min, max, openMin))
    {
        OStringStream os;
        os  << "Entry '" << key << "' = " << v << " is out of range:"
            << " allowed " << rangeText(min, max, openMin).c_str();
        if (!hint.empty())
        {
            os  << nl << "    " << hint.c_str();
        }
        fatal(dict, key, os.str());
    }
    return v;
}


Foam::scalar Foam::inputChecks::getScalarOrDefault
(
    const dictionary& dict,
    const word& key,
    const scalar deflt,
    const scalar min,
    const scalar max,
    const bool openMin,
    const std::string& hint
)
{
    if (!dict.found(key, keyType::LITERAL))
    {
        return deflt;
    }
    return getScalar(dict, key, min, max, openMin, hint);
}


Foam::scalar Foam::inputChecks::getPositive
(
    const dictionary& dict,
    const word& key,
    const std::string& hint
)
{
    return getScalar(dict, key, 0, GREAT, true, hint);
}


Foam::label Foam::inputChecks::getLabelOrDefault
(
    const dictionary& dict,
    const word& key,
    const label deflt,
    const label min,
    const label max
)
{
    if (!dict.found(key, keyType::LITERAL))
    {
        return deflt;
    }

    const label v = dict.get<label>(key, keyType::LITERAL);
    if (v < min || v > max)
    {
        OStringStream os;
        os  << "Entry '" << key << "' = " << v << " is out of range:"
            << " allowed [" << min << ", " << max << "]";
        fatal(dict, key, os.str());
    }
    return v;
}


Foam::word Foam::inputChecks::getChoice
(
    const dictionary& dict,
    const word& key,
    const wordList& allowed,
    const word& deflt
)
{
    if (!dict.found(key, keyType::LITERAL) && !deflt.empty())
    {
        return deflt;
    }

    const std::string allowedText(listText(allowed));

    const word v = get<word>(dict, key, "Allowed values: " + allowedText);

    if (!allowed.found(v))
    {
        fatal
        (
            dict, key,
            "Entry '" + key + "' = " + v + " is not a valid choice."
            "\n    Allowed values: " + allowedText
        );
    }
    return v;
}


// ************************************************************************* //
