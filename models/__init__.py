"""Robot description files (YAML), shipped inside the package as ``drake6r.models``."""
