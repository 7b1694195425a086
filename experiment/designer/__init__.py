"""``padlab design``: shape a profile (and an expression table) by feel, with the live face.

The designer's model is plain Python and fully scriptable (no Qt):

- :mod:`~experiment.designer.curve_edit`: drag operations that keep a curve valid;
- :mod:`~experiment.designer.document`: the profile file being edited (comments and
  key order kept, saved through the same checks as ``padlab validate``);
- :mod:`~experiment.designer.expression_edit`: FAP tables with mirrored left/right edits;
- :mod:`~experiment.designer.history`: undo/redo;
- :mod:`~experiment.designer.live`: the real :class:`ExpressiveModel` (one or two profiles);
- :mod:`~experiment.designer.session`: :class:`Designer`, everything the window can do.

The widgets in :mod:`experiment.designer.qt` only draw the model and forward gestures.
"""
