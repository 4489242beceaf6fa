"""The GL entry points, one module per concern; ``glcompat.gl`` re-exports them all."""
