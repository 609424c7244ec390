# Sources of this stage are listed here as they are written (see docs/architecture.md).
