"""The file boundary: located errors, YAML with positions, the checker that
collects problems, the registry of file kinds, and the project's folders."""
