"""Training and evaluation of the segmentation models (paper §III-C, §V-B) on the simulator's dataset.

``data`` (volunteer HDF5 files, folds, per-sequence dataset), ``augment`` (Table II, one draw per
sequence), ``loss`` (soft Dice, Eq. 2), ``metrics`` (per-frame Dice Eq. 4 / IoU, histograms),
``train`` (TBPTT training of one fold, resumable), ``evaluate`` (stateful streaming evaluation),
``loocv`` (all folds, Table III), ``presets`` (``paper``, ``cpu``, ``smoke``). The ``./dopus train``,
``evaluate`` and ``loocv`` commands are in ``dopus_perception.cli``. Importing this package imports torch.
"""
