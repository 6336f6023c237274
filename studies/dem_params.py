"""From a scene to the DEM layer's typed parameters (filled in when the DEM engine lands)."""


def contact_time_of(scene, mass):
    return None
