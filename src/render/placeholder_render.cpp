// (component render: sources land here)
