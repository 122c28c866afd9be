# Stage 'mesh': filled in by its implementation.
