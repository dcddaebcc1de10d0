"""The torch-free runtime: config, inputs and their validation, budget, sessions, results.

Import the submodules directly (``edgemesh.runtime.config``, ``.inputs``, ``.results``...);
this package imports nothing so that the detectors can use ``edgemesh.runtime.schema``
without cycles.
"""
