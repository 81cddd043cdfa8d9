"""What every stage shares: typed settings and their errors, atomic I/O and run metadata, process pools, keyed random streams, the step-log schema, plug-in loading, display names and colours."""
