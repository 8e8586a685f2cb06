package volvis.volume;

/**
 * Where a trilinear sample falls: the flat index {@link #index} of the cell's low corner voxel and the
 * fractional offsets in it. Found once by {@link Volume#locate} and then used for the value
 * ({@link Volume#interpolate}) and the gradient ({@link GradientVolume#interpolate}) of the same point,
 * so a shaded sample pays for the cell once. Mutable scratch, one per thread, reused.
 */
public final class Cell {
    public int index;
    public float fx;
    public float fy;
    public float fz;
}
