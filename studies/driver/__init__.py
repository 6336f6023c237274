"""The one run driver of both models: `spoutbed run SCENE --model tfm|dem --out DIR`.

studies.driver.loop.drive owns what is the same for every model (the time loop, output cadence by
simulated time, the averaging window, checkpoint and resume, the refusals of a folder holding
another run, the lock on the folder, SIGINT/SIGTERM, progress, the cost record). A model supplies a
small adapter (studies.driver.adapter.Adapter: build, step, the series values and averaged fields
of its state, its own state to save and load, its snapshot, its result); studies.runs.run_tfm and
studies.runs.run_dem hold the two adapters.
"""
