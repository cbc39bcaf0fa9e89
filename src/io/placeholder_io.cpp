// (component io: sources land here)
