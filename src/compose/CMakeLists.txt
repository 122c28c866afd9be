# Stage 'compose': filled in by its implementation.
