// (component pipeline: sources land here)
