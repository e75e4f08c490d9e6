"""Thesis Ch. 2, Part 2 (§2.7-2.9): the linear measurement model, uncertainty maps and measurement timing.

Sensitivities and the linear posterior (:mod:`.sensitivities`, :mod:`.model`,
Eqs. 2.19-2.40), the gravity-truncation process (:mod:`.pce`, :mod:`.truncation`), the
uncertainty maps (:mod:`.maps`, Tables 2.5-2.6) and the timing optimisation
(:mod:`.timing`, §2.9); :mod:`.curves`, :mod:`.store`, :mod:`.computed` and
:mod:`.figures` are what the rules call.
"""
