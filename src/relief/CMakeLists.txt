# Stage 'relief': filled in by its implementation.
