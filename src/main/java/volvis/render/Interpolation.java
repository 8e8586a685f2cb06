package volvis.render;

/** How a sample between voxels is reconstructed. */
public enum Interpolation {
    NEAREST,
    TRILINEAR
}
