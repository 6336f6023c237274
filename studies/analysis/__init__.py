"""From finished runs to numbers: profiles, errors against measurements, comparability, block-movement and circulation analyses."""
