// (component synth: sources land here)
