"""From numbers to what a reader sees: spoutbed compare, figures, field maps, the HTML report, the demo and the generated docs."""
