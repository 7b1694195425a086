"""PADlab runtime: model, devices, face renderer, protocol, session, data logging."""

__version__ = "0.1.0"
