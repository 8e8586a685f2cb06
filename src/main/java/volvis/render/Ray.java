package volvis.render;

/**
 * One ray, clipped to the volume, in the form the ray functions step through: the first sample at
 * voxel coordinates (x0, y0, z0), each next one (dx, dy, dz) further, {@code samples} in all. The world
 * direction (unit) and eye are kept for shading and for the slicer. Mutable, one per thread, reused.
 */
public final class Ray {
    public float x0;
    public float y0;
    public float z0;
    public float dx;
    public float dy;
    public float dz;
    public int samples;
    /**
     * The first sample a ray function need look at: those before it lie in blocks the frame's transfer function
     * leaves transparent, or for MIP in blocks at the volume's minimum ({@link FirstHits}); 0 where the frame does not know.
     */
    public int firstSample;
    /**
     * True if {@link FirstHits} passed over some of the ray's samples (before {@link #firstSample}, or past
     * {@link #samples}): for MIP, samples of exactly the volume's minimum.
     */
    public boolean passedOver;
    /** Unit direction in world space. */
    public double dirX;
    public double dirY;
    public double dirZ;
    /** World distance from the eye of the volume's entry and exit points. */
    public double tEnter;
    public double tExit;
    /**
     * The entry and exit points as fractional sample numbers along the ray from the first sample: entry in [−1, 0]
     * (before the first sample by the jitter), exit at or past the last of the ray's samples before {@link FirstHits}
     * cut any. Modes that take every point into account (MIP, MinIP, the average) sample them too
     * ({@link #entryX} and the rest), so that a face of the volume counts wherever the samples fall.
     */
    public float entry;
    public float exit;
    /**
     * The entry and exit points in voxel coordinates, found in double and held inside the ray's box (the volume shrunk by
     * {@link RaycastRenderer#INSET}, cut to the crop box): never outside the volume by rounding, on axes of any length.
     */
    public float entryX;
    public float entryY;
    public float entryZ;
    public float exitX;
    public float exitY;
    public float exitZ;
    /**
     * True if the ray enters where a crop face or the clipping plane cuts the volume (not at the volume's
     * own face), of unit normal (cutNx, cutNy, cutNz) in world units along the grid's axes: a mode may
     * light a solid that the cut opens with that normal, the gradient there saying nothing of the cut.
     */
    public boolean cut;
    public float cutNx;
    public float cutNy;
    public float cutNz;
}
