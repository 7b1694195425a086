"""The application: wiring a ``padlab run`` (or ``padlab demo``) session together.

This package sits above :mod:`experiment.session`: it opens the window and
the input device, loads the models, makes the data log and the streams, hands
them to :func:`experiment.session.runner.run_session` through the session's
interfaces, and does the command-line work around it (the identity dialog,
printing, SIGTERM, exit codes).

- :mod:`experiment.app.options` - what was asked (:class:`RunOptions`) and what was made.
- :mod:`experiment.app.prepare` - protocol, plan and session folder checks, before any window.
- :mod:`experiment.app.wiring` - the real collaborators (window, input, renderers, observers).
- :mod:`experiment.app.run` - the whole command: prepare, build, run, close, report.
"""
