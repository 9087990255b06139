"""Corpus locations and small input texts shared by the io tests."""
from __future__ import annotations

from pathlib import Path

CASES = Path(__file__).resolve().parents[2] / "r-test-cases"

#: every main MoorDyn input file of the corpus (driver files and data tables excluded)
MAIN_INPUTS = (
    "OC4Semi_WSt_WavesWN/NRELOffshrBsline5MW_OC4DeepCwindSemi_MoorDyn.dat",
    "md_5MW_OC4Semi/moordyn.dat",
    "md_case2/moordyn.dat",
    "md_case5/moordyn.dat",
    "md_cable/moordyn.dat",
    "md_lineFail/moordyn.dat",
    "md_VIV/moordyn.dat",
    "md_BdyExtLdDmpg/moordyn.dat",
    "MD_Shared/SharedMooring2.dat",
    "MHK_RM1_Floating_Tank-scaled/FRM1Q_MoorDyn.dat",
    "mdc_lines_OC3Hywind/lines.txt",
    "mdc_quasi_static_chain/WD0050_Chain.txt",
    "mdc_quasi_static_chain/WD0200_Chain.txt",
    "mdc_quasi_static_chain/WD0600_Chain.txt",
    "mdc_BodiesAndRods/BodiesAndRods.dat",
    "mdc_beam/BeamCantilevered.txt",
    "mdc_beam/BeamSimplySupported.txt",
    "mdc_lowe_and_langley_2006/line.txt",
    "mdc_polyester/simple.txt",
    "mdc_polyester/visco.txt",
    "mdc_syrope/exp_wc/line.txt",
    "mdc_seafloor/seafloor.txt",
    "mdc_wavekin_2/wavekin_2.txt",
    "mdc_viv/viv.txt",
    "mdc_MHK_RM1_Floating/MHK_RM1_Floating_MoorDyn.dat",
    "mdc_example_driver/body.txt",
    "moorpy_cases/case6.dat",
    "moorpy_cases/case8.dat",
    "moorpy_cases/case9.dat",
    "moorpy_cases/MoordynSemiTautUpd.dat",
    "IEA-15-240-RWT-UMaineSemi/IEA-15-240-RWT-UMaineSemi_MoorDyn.dat",
    "wecsim_RM3_v2/lines.txt",
    "wecsim_RM3_v1/lines.txt",
    "wecsim_MOST_IEA15_v1/lines.txt",
)

#: a small valid v2 file; tests break one piece of it at a time
MINIMAL = """\
--------------------- MoorDyn Input File ---------------------------
One chain line
---------------------- LINE TYPES -----------------------------------
TypeName Diam Mass/m EA     BA/-zeta EI      Cd  Ca  CdAx CaAx
(name)   (m)  (kg/m) (N)    (N-s/-)  (N-m^2) (-) (-) (-)  (-)
chain    0.1  150.0  1.0e9  -1.0     0       1.2 1.0 0.2  0.0
---------------------- POINTS ---------------------------------------
ID Attachment X     Y   Z      Mass Volume CdA Ca
(#) (-)       (m)   (m) (m)    (kg) (m^3)  (m^2) (-)
1  Fixed      400.0 0.0 -100.0 0    0      0   0
2  Coupled    0.0   0.0 -10.0  0    0      0   0
---------------------- LINES ----------------------------------------
ID LineType AttachA AttachB UnstrLen NumSegs LineOutputs
(#) (name)  (#)     (#)     (m)      (-)     (-)
1  chain    1       2       420.0    20      pt
---------------------- OPTIONS --------------------------------------
0.001  dtM            internal time step (s)
100.0  WtrDpth        water depth (m)
---------------------- OUTPUTS --------------------------------------
FairTen1
AnchTen1
---------------------- need this line -------------------------------
"""


def line_number(text: str, needle: str) -> int:
    """1-based number of the first line of ``text`` containing ``needle``."""
    for number, line in enumerate(text.splitlines(), start=1):
        if needle in line:
            return number
    raise AssertionError(f"{needle!r} not in text")
