"""The expressive-profile model: PAD corners and Act, Bézier curves, the
attack/decay rule, profile files, the step object and profile plots."""
