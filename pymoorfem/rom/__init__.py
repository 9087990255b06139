"""GNL-ANA: the reduced-order (Galerkin sine-mode) model of the taut vertical line, paper §3.2.

Public names
------------
TautLineParameters, FairleadExcitation   frozen parameter dataclasses (Table 1 defaults)
TautLineROM                              the model: tensors, linear frequencies, simulate()
TautLineResult                           u, w, E1 (Eq. 55), energy densities and rates (Fig. 16)
build_modal_tensors, ModalTensors        the exact modal coefficient tensors of Eq. (52)
amplitude_spectrum, amplitude_at         single-sided spectra (Table 2)
"""
from .modal_tensors import ModalTensors, build_modal_tensors
from .parameters import FairleadExcitation, TautLineParameters
from .spectra import amplitude_at, amplitude_spectrum
from .taut_line import TautLineResult, TautLineROM

__all__ = [
    "TautLineParameters",
    "FairleadExcitation",
    "TautLineROM",
    "TautLineResult",
    "ModalTensors",
    "build_modal_tensors",
    "amplitude_spectrum",
    "amplitude_at",
]
