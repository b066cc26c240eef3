"""Errors that the command line reports as one line with exit code 2 (bad input)."""


class InputError(Exception):
    """Bad user input: a scenario file, a SUMO file, a DEM or a command-line value.

    The message is a single line naming the file, the key and the rule broken,
    for example ``networks/hills/scenario.toml: uav.z_min: must be < uav.z_max``.
    """

    def __init__(self, source: str, key: str | None, rule: str) -> None:
        self.source = str(source)
        self.key = key
        self.rule = rule
        where = f"{self.source}: {key}" if key else self.source
        super().__init__(f"{where}: {rule}")
