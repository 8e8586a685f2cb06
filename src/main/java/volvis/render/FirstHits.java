package volvis.render;

import java.util.Arrays;
import volvis.volume.BlockBounds;
import volvis.volume.Volume;

/**
 * Per traced pixel of a frame, bounds on the world distances from the eye between which its ray can take a
 * sample in a block that is not empty ({@link EmptyBlocks}; for MIP, a block above the volume's minimum): the walk of
 * the ray's samples starts at the first bound and ends at the second, and a compositing or 2D-function ray that meets no
 * such block is black without a sample (a MIP ray keeps the few samples its rounding margins leave, and MIP's depth hint
 * may still take one sample outside the bounds, which can only be the minimum there). On a brain under its preset most
 * rays cross the volume's box without meeting one, and nine in ten of the walker's empty runs lay before a ray's first
 * sampled one.
 *
 * <p>Built per frame by casting the blocks forward: each block that is not empty and has a face neighbour that
 * is empty or beyond the grid (a boundary block) writes its least and greatest distance from the eye, rounded
 * outwards, into every traced pixel of the bounding rectangle of its eight projected corners, widened by a pixel;
 * each pixel keeps the least and the greatest. The corners are projected through the inverse of the camera's basis, so
 * that a basis that is not exactly orthonormal (an oblique grid's) projects where its rays go. Exact (the same samples
 * contribute, in the same order) because:
 * <ul>
 *   <li>A sample lies in the closed box of its cell's block. Let U be the union of the closed boxes of the blocks
 *       that are not empty, and P the first point of the ray (from the eye) in U, or the last. Unless P is the eye
 *       itself, P is on U's boundary, so one of the (up to eight) blocks around P is empty or beyond the grid;
 *       walking the face adjacencies among them from it to one that is not empty passes a boundary block that holds
 *       P. That block's distances bound P's, and P's ray goes through the block's projection, which lies in the
 *       hull of its projected corners (all in front of the eye; a box with a corner not in front covers the whole
 *       image).</li>
 *   <li>The samples' float positions are within 3.1e-4 voxels of the exact ray points when no axis is longer
 *       than {@link #MAX_AXIS} voxels (the start and step rounded to float, and two float operations, at
 *       coordinates under 2048), which {@link #margin} covers many times along the ray; the same bound keeps every
 *       sample inside [0, n − 1] on each axis (the rays are clipped {@link RaycastRenderer#INSET} inside), so none
 *       of the samples passed over is a lone sample outside the volume that the walker would take. Sideways, the
 *       pixel of widening covers that error wherever a pixel spans more than it, which is everywhere farther from the
 *       eye than a quarter of the distance below which a frame does without the bounds.</li>
 *   <li>A frame whose eye lies in U, within a voxel of it, or within four times the distance at which one pixel spans
 *       the sideways error, does without the bounds (null): the first bullet needs P off the eye, the second a pixel
 *       wider than the error.</li>
 * </ul>
 * For compositing, the 2D transfer function and MIP (not isosurfaces, which compare neighbouring samples), and not on a
 * volume one voxel thick, whose flat axis the rays do not follow. About a millisecond a frame on mni-t1 (4.7 k boundary
 * blocks, a 512² frame).
 */
final class FirstHits {
    /** The longest axis, in voxels, for which the rounding bound above holds. */
    static final int MAX_AXIS = 2048;

    /**
     * The bounds are cast only for at most one boundary block per this many traced pixels. Casting a block costs about
     * a ray's set-up; on the 512³ phantom (63 k boundary blocks) the bounds took 95 -> 81 ms from a full 512² frame
     * (262 k rays) but made a k = 3 frame (29 k rays) 21 -> 27 ms.
     */
    static final int PIXELS_PER_BLOCK = 4;

    private final float[] nearest;
    /** Per traced pixel, an upper bound on the distance of the ray's last sample in a block that is not empty. */
    private final float[] farthest;
    private final int columns;
    private final int jump;
    /** World distance the float positions may lie off the exact ray, many times over. */
    private final double margin;
    private final boolean blackWhenMissed;

    private FirstHits(float[] nearest, float[] farthest, int columns, int jump, double margin, boolean blackWhenMissed) {
        this.blackWhenMissed = blackWhenMissed;
        this.nearest = nearest;
        this.farthest = farthest;
        this.columns = columns;
        this.jump = jump;
        this.margin = margin;
    }

    /**
     * Whether frame {@code f} passes over the samples before its rays' first hits: compositing and the 2D function
     * with their empty blocks, and MIP with trilinear or nearest samples and skipping on, whose blocks at the volume's
     * minimum hold only samples of exactly that value (a cubic filter's samples there may dip below it).
     */
    static boolean applies(Frame f) {
        return fits(f.volume) && (isMip(f) || hasTransferFunctionBlocks(f));
    }

    private static boolean fits(Volume v) {
        return fits(v.nx()) && fits(v.ny()) && fits(v.nz());
    }

    /** Compositing's or the 2D function's frame with its empty blocks. */
    private static boolean hasTransferFunctionBlocks(Frame f) {
        if (f.emptyBlocks == null) {
            return false;
        }
        ModeDefinition.Colouring c = f.settings.mode().definition().colouring();
        return c == ModeDefinition.Colouring.TRANSFER_FUNCTION_1D || c == ModeDefinition.Colouring.TRANSFER_FUNCTION_2D;
    }

    /**
     * MIP's bounds pay for their cost (a cast of the boundary blocks each frame, a look-up a ray) only where many
     * blocks are at the minimum: on mni-t1 (75 % of its blocks) MIP took 23 % less time with them, on stent-ct (20 %)
     * 7 % more. They are used where at least this share of the blocks is at the minimum.
     */
    static final double MIP_FLOOR_SHARE = 0.5;

    private static boolean isMip(Frame f) {
        return f.settings.mode() == RenderMode.MIP && f.skipping && f.cubic == null
                && mipBlocks(f.volume).floorShare() >= MIP_FLOOR_SHARE;
    }

    /**
     * A frame's blocks as {@link EmptyBlocks#clearance} would mark them (negative: may show), with its boundary blocks
     * and the share of its blocks that may not.
     */
    static final class Blocks {
        /** Held weakly, so that the last volume's bounds do not outlive it here (the marks are a byte a block). */
        private final java.lang.ref.WeakReference<BlockBounds> bounds;
        private final byte[] marks;
        private final int[] boundary;
        private final double floorShare;

        Blocks(BlockBounds bounds, byte[] marks, int[] boundary, double floorShare) {
            this.bounds = new java.lang.ref.WeakReference<>(bounds);
            this.marks = marks;
            this.boundary = boundary;
            this.floorShare = floorShare;
        }

        byte[] marks() {
            return marks;
        }

        int[] boundary() {
            return boundary;
        }

        double floorShare() {
            return floorShare;
        }
    }

    /** MIP's blocks of the last volume asked for: the same for every frame of it. */
    private static volatile Blocks lastMip;

    /**
     * MIP's blocks: a block may change a pixel unless its samples' upper bound is the volume's minimum, where every
     * corner of every cell is that value and so is every trilinear (or nearest) sample, exactly.
     */
    static Blocks mipBlocks(Volume v) {
        BlockBounds bb = v.blockBounds();
        Blocks last = lastMip;
        if (last != null && last.bounds.get() == bb) {
            return last;
        }
        float[] hi = bb.upper();
        float floor = v.min();
        byte[] marks = new byte[hi.length];
        int atFloor = 0;
        for (int b = 0; b < hi.length; b++) {
            marks[b] = hi[b] > floor ? (byte) -1 : (byte) 1;
            atFloor += marks[b] > 0 ? 1 : 0;
        }
        Blocks made = new Blocks(bb, marks, EmptyBlocks.boundaryOf(marks, bb), atFloor / (double) hi.length);
        lastMip = made;
        return made;
    }

    /** True if the rays that meet no block that may show are black (compositing's and the 2D function's). */
    boolean blackWhenMissed() {
        return blackWhenMissed;
    }

    private static boolean fits(int n) {
        return n >= 2 && n <= MAX_AXIS;
    }

    /**
     * The first hits of the rays of {@code f} through the pixels a frame of resolution jump {@code jump} traces
     * (every {@code jump}-th of each row and column), or null where they do not apply.
     */
    static FirstHits of(Frame f, int jump) {
        Volume v = f.volume;
        if (!fits(v)) {
            return null;
        }
        byte[] marks;
        int[] boundary;
        boolean mip = isMip(f);
        if (mip) {
            Blocks blocks = mipBlocks(v);
            marks = blocks.marks();
            boundary = blocks.boundary();
        } else if (hasTransferFunctionBlocks(f)) {
            marks = f.emptyBlocks.clearance;
            boundary = f.emptyBlocks.boundaryBlocks();
        } else {
            return null;
        }
        int columns = (f.width + jump - 1) / jump;
        int rows = (f.height + jump - 1) / jump;
        if (boundary.length > (long) columns * rows / PIXELS_PER_BLOCK) {
            // casting more blocks than this costs more than the rays it can spare: the frame does without
            return null;
        }
        BlockBounds bb = v.blockBounds();
        double[] o = v.origin();
        double[] s = v.spacing();
        double maxSpacing = Math.max(s[0], Math.max(s[1], s[2]));
        double xMax = v.nx() - 1;
        double yMax = v.ny() - 1;
        double zMax = v.nz() - 1;
        Camera cam = f.camera;
        double[] eye = cam.eye();
        // a pixel's ray runs along u·right + v·up + forward (Camera.rayDirection): a point is seen at (u, v) = (a / t, b / t)
        // where (a, b, t) solves [right up forward] (a, b, t) = its offset from the eye. The rows of that matrix's inverse
        // give them, which for an exactly orthonormal basis are the basis itself; an oblique grid's (Grid allows
        // directions orthonormal to 1e-4) is not quite, and its pixels would be off by up to a pixel at 4096².
        double[][] dual = dualRows(cam.right(), cam.up(), cam.forward());
        if (dual == null) {
            return null;
        }
        double[] right = dual[0];
        double[] up = dual[1];
        double[] fwd = dual[2];
        double ex = (eye[0] - o[0]) / s[0];
        double ey = (eye[1] - o[1]) / s[1];
        double ez = (eye[2] - o[2]) / s[2];
        // A ray from inside the union of those blocks meets it at its start, not on its boundary; and close to the eye a
        // pixel's widening is narrower than the float positions' sideways error (3.1e-4 voxels). So a frame whose eye is
        // within a voxel of such a block, or within four times the distance at which a pixel spans that error, does
        // without the bounds.
        double lateral = 3.1e-4 * Math.sqrt(3) * maxSpacing;
        double pixel = Math.min(2 * cam.tanHalfFovX() / f.width, 2 * cam.tanHalfFovY() / f.height);
        double nearWorld = Math.max(maxSpacing, 4 * lateral / pixel);
        double nearVoxels = nearWorld / Math.min(s[0], Math.min(s[1], s[2]));
        if (eyeInBlockNotEmpty(marks, bb, ex, ey, ez, xMax, yMax, zMax, nearVoxels)) {
            return null;
        }
        float[] nearest = new float[columns * rows];
        Arrays.fill(nearest, Float.POSITIVE_INFINITY);
        float[] farthest = new float[columns * rows];
        // a voxel point q lies at o + q∘s: its offset from the eye is (q − e)∘s, so these carry the spacing
        double rx = s[0] * right[0];
        double ry = s[1] * right[1];
        double rz = s[2] * right[2];
        double ux = s[0] * up[0];
        double uy = s[1] * up[1];
        double uz = s[2] * up[2];
        double fx = s[0] * fwd[0];
        double fy = s[1] * fwd[1];
        double fz = s[2] * fwd[2];
        double halfW = 0.5 * f.width;
        double halfH = 0.5 * f.height;
        double scaleX = halfW / cam.tanHalfFovX();
        double scaleY = halfH / cam.tanHalfFovY();
        int bx = bb.blocksX();
        int by = bb.blocksY();
        int size = 1 << BlockBounds.SHIFT;
        double[] cr = new double[6];
        double[] cu = new double[6];
        double[] cf = new double[6];
        for (int b : boundary) {
            int i = b % bx;
            int j = (b / bx) % by;
            int k = b / (bx * by);
            double x0 = i * size;
            double x1 = Math.min(x0 + size, xMax);
            double y0 = j * size;
            double y1 = Math.min(y0 + size, yMax);
            double z0 = k * size;
            double z1 = Math.min(z0 + size, zMax);
            double dx = (clamp(ex, x0, x1) - ex) * s[0];
            double dy = (clamp(ey, y0, y1) - ey) * s[1];
            double dz = (clamp(ez, z0, z1) - ez) * s[2];
            double m = Math.sqrt(dx * dx + dy * dy + dz * dz);
            float mf = (float) m;
            if (mf > m) {
                mf = Math.nextDown(mf);
            }
            // the farthest point of the box: its far corner on each axis
            double gx = Math.max(ex - x0, x1 - ex) * s[0];
            double gy = Math.max(ey - y0, y1 - ey) * s[1];
            double gz = Math.max(ez - z0, z1 - ez) * s[2];
            double g = Math.sqrt(gx * gx + gy * gy + gz * gz);
            float gf = (float) g;
            if (gf < g) {
                gf = Math.nextUp(gf);
            }
            // each axis's two contributions to the corners' camera coordinates
            axis(cr, cu, cf, 0, x0 - ex, x1 - ex, rx, ux, fx);
            axis(cr, cu, cf, 2, y0 - ey, y1 - ey, ry, uy, fy);
            axis(cr, cu, cf, 4, z0 - ez, z1 - ez, rz, uz, fz);
            double loX = Double.POSITIVE_INFINITY;
            double hiX = Double.NEGATIVE_INFINITY;
            double loY = Double.POSITIVE_INFINITY;
            double hiY = Double.NEGATIVE_INFINITY;
            boolean inFront = true;
            for (int c = 0; c < 8; c++) {
                // the corner's x, y and z ends
                int a = c & 1;
                int b2 = 2 + (c >> 1 & 1);
                int b3 = 4 + (c >> 2 & 1);
                double depth = cf[a] + cf[b2] + cf[b3];
                if (!(depth > 0)) {
                    inFront = false;
                    break;
                }
                double px = halfW + scaleX * (cr[a] + cr[b2] + cr[b3]) / depth;
                double py = halfH - scaleY * (cu[a] + cu[b2] + cu[b3]) / depth;
                loX = Math.min(loX, px);
                hiX = Math.max(hiX, px);
                loY = Math.min(loY, py);
                hiY = Math.max(hiY, py);
            }
            int pxLo;
            int pxHi;
            int pyLo;
            int pyHi;
            if (inFront && loX <= hiX && loY <= hiY) {
                // pixel p's ray goes through image point p + 0.5; a pixel more on each side for the rounding
                pxLo = (int) Math.max(0, Math.ceil(loX - 0.5) - 1);
                pxHi = (int) Math.min(f.width - 1, Math.floor(hiX - 0.5) + 1);
                pyLo = (int) Math.max(0, Math.ceil(loY - 0.5) - 1);
                pyHi = (int) Math.min(f.height - 1, Math.floor(hiY - 0.5) + 1);
            } else {
                pxLo = 0;
                pxHi = f.width - 1;
                pyLo = 0;
                pyHi = f.height - 1;
            }
            int cLo = (pxLo + jump - 1) / jump;
            int cHi = pxHi / jump;
            int rLo = (pyLo + jump - 1) / jump;
            int rHi = pyHi / jump;
            for (int r = rLo; r <= rHi; r++) {
                int row = r * columns;
                for (int q = row + cLo, end = row + cHi; q <= end; q++) {
                    if (mf < nearest[q]) {
                        nearest[q] = mf;
                    }
                    if (gf > farthest[q]) {
                        farthest[q] = gf;
                    }
                }
            }
        }
        return new FirstHits(nearest, farthest, columns, jump, 0.01 * maxSpacing, !mip);
    }

    /**
     * How many of the ray's first samples (the ray of {@code cell}, at {@code tStart} +
     * s·{@code step} for s below {@code samples}) a ray function need look at: those after lie beyond every
     * block that is not empty on the ray.
     */
    int sampleCount(int cell, double tStart, double step, int samples) {
        float g = farthest[cell];
        // a sample more for the rounding of this division
        double count = Math.ceil((g + margin - tStart) / step) + 2;
        // clamped as ints (NaN gives 0, ±∞ saturate): no branch whose side depends on the view
        return Math.max(0, Math.min(samples, (int) count));
    }

    /** True if the eye (voxel coordinates) lies in, or within {@code near} voxels of, the box of a block that is not empty. */
    static boolean eyeInBlockNotEmpty(byte[] clearance, BlockBounds bb, double ex, double ey, double ez,
            double xMax, double yMax, double zMax, double near) {
        if (!(ex >= -near && ey >= -near && ez >= -near && ex <= xMax + near && ey <= yMax + near && ez <= zMax + near)) {
            return false;
        }
        int[] lo = new int[3];
        int[] hi = new int[3];
        double[] e = {ex, ey, ez};
        int[] n = {bb.blocksX(), bb.blocksY(), bb.blocksZ()};
        int size = 1 << BlockBounds.SHIFT;
        for (int a = 0; a < 3; a++) {
            lo[a] = Math.max(0, Math.min(n[a] - 1, (int) Math.floor((e[a] - near) / size)));
            hi[a] = Math.max(0, Math.min(n[a] - 1, (int) Math.floor((e[a] + near) / size)));
        }
        for (int k = lo[2]; k <= hi[2]; k++) {
            for (int j = lo[1]; j <= hi[1]; j++) {
                for (int i = lo[0]; i <= hi[0]; i++) {
                    if (clearance[i + n[0] * (j + n[1] * k)] < 0) {
                        return true;
                    }
                }
            }
        }
        return false;
    }

    /** The rows of the inverse of the matrix whose columns are {@code a}, {@code b}, {@code c}; null if it is singular. */
    static double[][] dualRows(double[] a, double[] b, double[] c) {
        // the inverse's rows are the cross products of pairs of columns over the determinant
        double[] bc = Camera.cross(b, c);
        double[] ca = Camera.cross(c, a);
        double[] ab = Camera.cross(a, b);
        double det = Camera.dot(a, bc);
        if (!(Math.abs(det) > 1e-12)) {
            return null;
        }
        double[][] rows = {bc, ca, ab};
        for (double[] r : rows) {
            for (int i = 0; i < 3; i++) {
                r[i] /= det;
            }
        }
        return rows;
    }

    private static void axis(double[] r, double[] u, double[] f, int at, double lo, double hi, double ra, double ua, double fa) {
        r[at] = lo * ra;
        r[at + 1] = hi * ra;
        u[at] = lo * ua;
        u[at + 1] = hi * ua;
        f[at] = lo * fa;
        f[at + 1] = hi * fa;
    }

    private static double clamp(double x, double lo, double hi) {
        return x < lo ? lo : x > hi ? hi : x;
    }

    /**
     * Where the bounds of traced pixel ({@code px}, {@code py}) are kept: the {@code cell} of the methods below. The
     * traced pixels of a row have consecutive cells.
     */
    int cell(int px, int py) {
        return (py / jump) * columns + px / jump;
    }

    /** The lower bound of the ray of {@code cell}: +∞ if it meets no block that is not empty. */
    float nearest(int cell) {
        return nearest[cell];
    }

    /** The upper bound of the ray of {@code cell} (0 if it meets no block that is not empty). */
    float farthest(int cell) {
        return farthest[cell];
    }

    /** True if the ray of {@code cell} meets no block that is not empty. */
    boolean missesAll(int cell) {
        return nearest[cell] == Float.POSITIVE_INFINITY;
    }

    /**
     * The first sample the ray of {@code cell} may take, its samples at
     * {@code tStart} + s·{@code step} from the eye for s below {@code samples}: {@code samples} if it meets no
     * block that is not empty.
     */
    int firstSample(int cell, double tStart, double step, int samples) {
        float m = nearest[cell];
        // a sample more for the rounding of this division; a ray that meets none (+∞) passes over all of them
        double first = Math.floor((m - margin - tStart) / step) - 1;
        return Math.max(0, Math.min(samples, (int) first));
    }
}
