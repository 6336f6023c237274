"""What a run leaves on disk and how it is read back: result.nc (CF-1.10), run.json, standard errors, tables, atomic writes."""
