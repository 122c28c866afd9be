# Stage 'render': filled in by its implementation.
