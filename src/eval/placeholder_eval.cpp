// (component eval: sources land here)
