"""Configuration: TOML into frozen, validated dataclasses (``scenario``, ``sweep``), the
``[expect]`` tables (``expect``) and the run summary's schema (``summary``).  Validates,
never runs."""
