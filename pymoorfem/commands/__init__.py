"""The commands of the ``pymoorfem`` command line, one module per group (:mod:`pymoorfem.cli` is the entry
point): each module's ``add_commands(sub)`` adds its subcommands, whose ``func`` runs them.

``reproduce`` · ``bench`` · ``run``, ``compare``, ``linearize``, ``check`` (:mod:`.run`) · ``campaign`` ·
``build-fmu``, ``build-capi`` (:mod:`.build`); :mod:`.common` holds what they share.
"""
