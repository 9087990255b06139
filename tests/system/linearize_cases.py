"""Small MoorDyn inputs for the linearisation tests: every kind of coupled DOF and of internal unknown."""
from __future__ import annotations

#: a coupled body (three catenaries, one attached point with mass and volume, so that the geometric terms of
#: the moment rows carry its weight), one of its lines through a free point (mass, volume, drag) to its
#: anchor, and a coupled point with a line of its own; the seabed touched by the long lines
BODY_AND_POINTS = """--------------------- MoorDyn Input File ------------------------------------
linearisation test: coupled body, free point, coupled point
----------------------- LINE TYPES ------------------------------------------
TypeName   Diam    Mass/m     EA         BA/-zeta    EI    Cd     Ca     CdAx    CaAx
(name)     (m)     (kg/m)     (N)        (N-s/-)     (-)   (-)    (-)    (-)     (-)
chain      0.09    77.7066    384.243E6  -0.8        0     1.6    1.0    0.1     0.0
----------------------- BODIES ----------------------------------------------
ID   Attachment  X0   Y0   Z0   r0    p0    y0   Mass  CG*   I*     Volume  CdA*   Ca*
(#)     (-)      (m)  (m)  (m) (deg) (deg) (deg) (kg)  (m) (kg-m^2) (m^3)   (m^2)  (-)
1    Coupled      0    0  -70    0     0     0     0    0     0       0       0     0
---------------------- POINTS ------------------------------------------------
ID    Attachment  X       Y       Z       Mass    Volume  CdA    Ca
(#)   (-)         (m)     (m)     (m)     (kg)    (m^3)   (m^2)  (-)
1     Fixed       853.87  0       -320.0  0       0       0      0
2     Fixed       -426.94 739.47  -320.0  0       0       0      0
3     Fixed       -426.94 -739.47 -320.0  0       0       0      0
4     Body1       5.2     0.0     0.0     2.0e4   4.0     0      0
5     Body1       -2.6    4.5     0.0     0       0       0      0
6     Body1       -2.6    -4.5    0.0     0       0       0      0
7     Free        420.0   0.0     -250.0  1.0e3   3.0     2.0    1.0
8     Fixed       0.0     -300.0  -320.0  0       0       0      0
9     Coupled     0.0     -60.0   -60.0   0       0       0      0
---------------------- LINES -------------------------------------------------
ID   LineType   AttachA  AttachB  UnstrLen  NumSegs  LineOutputs
(#)   (name)     (#)      (#)       (m)       (-)     (-)
1     chain      1        7         450.0     10      -
2     chain      7        4         470.0     10      -
3     chain      2        5         902.2     16      -
4     chain      3        6         902.2     16      -
5     chain      8        9         330.0     10      -
---------------------- OPTIONS -----------------------------------------------
3.0e6         kBot
3.0e5         cBot
1025.0        WtrDnsty
320           WtrDpth
100.0         TmaxIC
1             disableOutTime
---------------------- OUTPUTS -----------------------------------------------
FairTen1
------------------------- need this line --------------------------------------
"""
