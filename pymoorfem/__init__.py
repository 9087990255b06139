"""pymoorfem: the finite-strain mooring-line model of Agarwal, Sánchez Gómez and Colomés
(GNL-FEM and GNL-ANA) behind MoorDyn's interfaces."""
__version__ = "0.1.0"

__all__ = ["__version__"]
