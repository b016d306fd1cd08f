#!/bin/bash
#------------------------------------------------------------------------------
# Plane Couette flow is exact with Ladd's moving-wall bounce-back for any
# tau: profile u = U z/H to round-off and wall shear stress mu U/H to 1e-10
# relative (double), for BGK and TRT, D3Q15 and D3Q19, tau near 1/2 included.
# Single precision: 1e-5 (profile), 1e-4 (stress). Also reads the VTK output
# back with VTK's reader, and checks that no DEM code is loaded.
#------------------------------------------------------------------------------
. "$LBMDEMFOAM_PROJECT_DIR/tests/cases/caseFunctions"

readVtk="$LBMDEMFOAM_PROJECT_DIR/platforms/$WM_OPTIONS/testTools/readVtkImage"
U=0.1; H=1.6e-4; mu=0.0206

# check <case> <profile tol> <stress tol>
check()
{
    local c="$1" t
    t=$(latestTime "$c")
    awk -v U=$U -v H=$H '!/^#/ { e = ($2 - U*$1/H)/U; if (e < 0) e = -e; if (e > m) m = e } END { printf "%.3e\n", m }' \
        "$c/postProcessing/profile/$t/profile.dat" > "$c/profileError"
    checkLess "$(cat "$c/profileError")" "$2" "$c profile max |u - U z/H|/U"

    tail -1 "$c/postProcessing/wallStress/0/wallStress.dat" | awk -v U=$U -v H=$H -v mu=$mu \
        '{ ex = mu*U/H; a = ($2 - ex)/ex; b = (-$6 - ex)/ex; if (a < 0) a = -a; if (b < 0) b = -b; printf "%.3e\n", (a > b ? a : b) }' \
        > "$c/stressError"
    checkLess "$(cat "$c/stressError")" "$3" "$c wall stress relative error"
}

# make <name> <lattice> <collision> <precision> <tau> <endTime>
make()
{
    copyCase lbm/couette "$1"
    setEntry "$1/constant/fluidProperties" lattice "$2"
    setEntry "$1/constant/fluidProperties" collision "$3"
    setEntry "$1/constant/fluidProperties" precision "$4"
    setEntry "$1/constant/fluidProperties" tau "$5"
    setEntry "$1/constant/boxProperties" L "(1e-5 1e-5 1.6e-4)"
    setEntry "$1/system/controlDict" endTime "$6"
    setEntry "$1/system/controlDict" writeInterval "$6"
    runCase "$1" || fail "$1 run failed: $(tail -5 "$1/log.lbmDemFoam")"
}

# Time to converge ~ 5 H^2/nu; nu is fixed, tau sets the time step only
make bgk15 D3Q15 BGK double 0.8 0.008
check bgk15 1e-12 1e-10

# A fluid-only case loads no DEM or coupling code
checkGrep bgk15/log.lbmDemFoam "^Project libraries loaded: \(.*libLBM.so" "libLBM loaded"
grep "^Project libraries loaded:" bgk15/log.lbmDemFoam | grep -Eq "DEM|coupling|Coupling" \
    && fail "a fluid-only case loaded DEM or coupling code: $(grep '^Project libraries' bgk15/log.lbmDemFoam)"
note "ok: no DEM or coupling library loaded"
make trt15 D3Q15 TRT double 1.5 0.008
check trt15 1e-12 1e-10
make trt19 D3Q19 TRT double 0.8 0.008
check trt19 1e-12 1e-10
make bgk19 D3Q19 BGK double 0.506 0.008
check bgk19 1e-10 1e-10     # tau - 1/2 = 0.006: 2e5 steps of round-off
make single15 D3Q15 TRT single 0.8 0.008
check single15 1e-5 1e-4

# The VTK files are read back by VTK and hold the same profile
vti=$(ls trt15/VTK/fluid_*.vti | tail -1)
[ -n "$vti" ] || fail "no VTK output in trt15/VTK"
checkGrep trt15/VTK/fluid.vti.series "$(basename "$vti")" "series file lists $(basename "$vti")"
"$readVtk" "$vti" U > vtk.txt || fail "VTK reader could not read $vti"
checkGrep vtk.txt "^dims 1 1 16$" "VTK dimensions are the lattice's"
awk -v U=$U -v H=$H '/^[0-9]/ { z = ($1 + 0.5)*H/16; e = ($2 - U*z/H)/U; if (e < 0) e = -e; if (e > m) m = e; n++ } END { printf "%.3e %d\n", m, n }' vtk.txt > vtkError
read vtkErr vtkCells < vtkError
[ "$vtkCells" -eq 16 ] || fail "VTK U has $vtkCells cells, expected 16"
checkLess "$vtkErr" 1e-12 "VTK U profile error"
"$readVtk" "$vti" rho | awk '/^[0-9]/ { d = $2 - 1165; if (d < 0) d = -d; if (d > m) m = d } END { exit !(m < 1e-9) }' \
    || fail "VTK rho is not 1165 kg/m^3"
note "ok: VTK rho = 1165 kg/m^3"

echo "PASS"
#------------------------------------------------------------------------------
