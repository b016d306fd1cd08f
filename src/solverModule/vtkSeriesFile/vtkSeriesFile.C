/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "vtkSeriesFile.H"

#include <fstream>
#include <iomanip>
#include <regex>
#include <cstdio>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::vtkSeriesFile::vtkSeriesFile
(
    const std::string& file,
    const double startTime
)
:
    file_(file),
    entries_()
{
    std::ifstream is(file_);
    const std::regex entry
    (
        R"rx("name"\s*:\s*"([^"]+)"\s*,\s*"time"\s*:\s*([-+0-9.eE]+))rx"
    );
    std::string line;
    while (std::getline(is, line))
    {
        std::smatch m;
        if (std::regex_search(line, m, entry))
        {
            const double t = std::stod(m[2]);
            if (t <= startTime*(1 + 1e-12))
            {
                entries_.emplace_back(m[1], t);
            }
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::vtkSeriesFile::add(const std::string& name, const double time)
{
    for (auto it = entries_.begin(); it != entries_.end(); )
    {
        it = (it->first == name ? entries_.erase(it) : it + 1);
    }
    entries_.emplace_back(name, time);

    const std::string tmp = file_ + ".tmp";
    {
        std::ofstream os(tmp);
        os  << "{\n  \"file-series-version\" : \"1.0\",\n  \"files\" : [\n";
        for (std::size_t i = 0; i < entries_.size(); ++i)
        {
            os  << "    { \"name\" : \"" << entries_[i].first
                << "\", \"time\" : " << std::setprecision(12)
                << entries_[i].second << " }"
                << (i + 1 < entries_.size() ? "," : "") << "\n";
        }
        os  << "  ]\n}\n";
        if (!os.good())
        {
            return false;
        }
    }
    // Atomic replacement: a crash never leaves a half-written series
    return std::rename(tmp.c_str(), file_.c_str()) == 0;
}


// ************************************************************************* //
