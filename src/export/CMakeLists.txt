# Stage 'export': filled in by its implementation.
