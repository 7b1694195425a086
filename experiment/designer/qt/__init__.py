"""The design window's Qt widgets (PyQt6): thin views over the designer's model."""
