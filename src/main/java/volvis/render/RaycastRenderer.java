package volvis.render;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CancellationException;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.AtomicLong;
import volvis.volume.Volume;

/**
 * Casts one ray per pixel (or per k-th pixel in interactive mode) through a {@link Scene}, on a fixed
 * pool of threads that take 32 x 32 tiles from a shared counter, so that both cores finish together.
 * Each pixel depends only on its own ray, so the image is the same for any number of threads.
 *
 * <p>Each call to {@link #render} supersedes the one before: a render still running when a new one
 * starts, or when {@link #cancel} is called, stops at its next tile and throws
 * {@link CancellationException}.
 *
 * <p>Limits: scalar volumes only; one light, at the eye; no shadows or scattering; the image is
 * composited over black.
 */
public final class RaycastRenderer implements AutoCloseable {
    static final int TILE = 32;
    /**
     * Rays are clipped to the volume shrunk by this many voxels on each side, more than the float rounding
     * of sample positions on axes of up to some 8000 voxels (a float's spacing there is 5e-4), so that no
     * sample rounds to outside the volume: that case would be a branch the JIT first meets late and
     * recompiles the ray loop for, and the samples lost are within a thousandth of a voxel of a face. On
     * longer axes a sample can round onto the far face or past it; the samplers clamp and test for it.
     */
    static final double INSET = 1e-3;

    private final int threads;
    private final ExecutorService pool;
    private final AtomicLong generation = new AtomicLong();
    /** Package-private switch for tests that compare skipping against plain marching. */
    private volatile boolean skipping = true;
    /** The last frame's empty-block flags: a new frame with the same volume, table and step reuses them. */
    private volatile EmptyBlocks lastEmptyBlocks;

    /**
     * A renderer on {@code threads} threads (at least 1): the thread that asks for a frame and up to {@code threads} − 1
     * workers of its own (made when first needed).
     */
    public RaycastRenderer(int threads) {
        if (threads < 1) {
            throw new IllegalArgumentException("threads must be at least 1: " + threads);
        }
        this.threads = threads;
        AtomicInteger n = new AtomicInteger();
        this.pool = Executors.newFixedThreadPool(Math.max(1, threads - 1), r -> {
            Thread t = new Thread(r, "volvis-render-" + n.incrementAndGet());
            t.setDaemon(true);
            return t;
        });
    }

    /** A renderer on all cores. */
    public RaycastRenderer() {
        this(Runtime.getRuntime().availableProcessors());
    }

    public int threads() {
        return threads;
    }

    /** Turns empty-space skipping on or off (on by default); the image is the same either way. */
    void setSkipping(boolean on) {
        skipping = on;
    }

    /** Stops the render in progress, if any. */
    public void cancel() {
        generation.incrementAndGet();
    }

    /**
     * Refuses, in one line, settings whose step is too small for {@code volume} (a ray across it would take more than
     * {@link Frame#MAX_SAMPLES_PER_RAY} samples), as {@link #render} does for any volume with a finite value: for a
     * caller that names the file first.
     */
    public static void checkStep(volvis.volume.Volume volume, RenderSettings settings) {
        Frame.checkStep(volume, Frame.step(volume, settings));
    }

    /**
     * The step a frame of {@code volume} takes when its settings give none: half the smallest spacing, but no less
     * than the least that renders.
     */
    public static double defaultStep(volvis.volume.Volume volume) {
        return Frame.defaultStep(volume);
    }

    /** The smallest step that renders {@code volume}, a thousandth above the least (see {@link #checkStep}). */
    public static double leastStep(volvis.volume.Volume volume) {
        return Frame.leastStep(volume);
    }

    /**
     * Renders a {@code width} x {@code height} frame, blocking until it is done.
     *
     * @throws CancellationException if the render was cancelled or superseded
     */
    public RenderResult render(Scene scene, Camera camera, int width, int height, RenderSettings settings) {
        return render(scene, camera, width, height, settings, threads);
    }

    /**
     * As {@link #render(Scene, Camera, int, int, RenderSettings)} on at most {@code maxThreads} of the
     * renderer's threads (the window leaves a core to its event thread for interactive frames). The
     * pixels do not depend on the number of threads.
     */
    public RenderResult render(Scene scene, Camera camera, int width, int height, RenderSettings settings, int maxThreads) {
        if (width < 1 || height < 1) {
            throw new IllegalArgumentException("image size must be positive: " + width + " x " + height);
        }
        long start = System.nanoTime();
        final long myGeneration = generation.incrementAndGet();
        volvis.volume.Volume volume = scene.volume();
        if (volume.nonFiniteCount() == volume.voxelCount() || volume.nothingToDraw() != null) {
            // nothing but NaN and infinities: every voxel is background, which draws as a ray that meets nothing; and a
            // line or a point of voxels has no area: only a ray exactly in its plane would meet it, which an odd image
            // size's middle row can be, so that it drew as a stripe at some sizes and not at others
            int[] blank = new int[width * height];
            java.util.Arrays.fill(blank, Pixels.argb(0, 0, 0));
            return new RenderResult(blank, width, height, settings.interactive(), System.nanoTime() - start, 1);
        }
        Frame frame = new Frame(scene, camera, settings, width, height, skipping, lastEmptyBlocks,
                () -> generation.get() != myGeneration);
        if (frame.emptyBlocks != null) {
            lastEmptyBlocks = frame.emptyBlocks;
        }
        int[] image = new int[width * height];
        int jump = settings.interactive() ? settings.jump() : 1;
        FirstHits hits = FirstHits.of(frame, jump);
        int tilesX = (width + TILE - 1) / TILE;
        int tilesY = (height + TILE - 1) / TILE;
        int tileCount = tilesX * tilesY;
        AtomicInteger next = new AtomicInteger();
        int used = Math.max(1, Math.min(threads, maxThreads));
        Thread caller = Thread.currentThread();
        onAll(used, () -> {
            TileTracer tracer = new TileTracer(frame, image, jump, hits);
            int tile;
            while ((tile = next.getAndIncrement()) < tileCount) {
                if (generation.get() != myGeneration) {
                    return;
                }
                if (Thread.currentThread() == caller && caller.isInterrupted()) {
                    // an interrupt of the caller cancels the frame (and stops the workers), the flag kept
                    generation.incrementAndGet();
                    return;
                }
                int x0 = (tile % tilesX) * TILE;
                int y0 = (tile / tilesX) * TILE;
                tracer.trace(x0, y0, Math.min(x0 + TILE, width), Math.min(y0 + TILE, height));
            }
        });
        if (generation.get() != myGeneration) {
            throw new CancellationException("render superseded or cancelled");
        }
        if (jump > 1) {
            // the fill in bands of rows on the same threads: at k = 3 it is a seventh of a frame's work
            int bands = (height + FILL_BAND - 1) / FILL_BAND;
            AtomicInteger nextBand = new AtomicInteger();
            onAll(used, () -> {
                int band;
                while ((band = nextBand.getAndIncrement()) < bands) {
                    Upsampler.fillRows(image, width, height, jump, band * FILL_BAND, Math.min(height, (band + 1) * FILL_BAND));
                }
            });
        }
        return new RenderResult(image, width, height, settings.interactive(), System.nanoTime() - start, used);
    }

    /**
     * Runs {@code worker} on {@code n} threads at once, this one among them, and waits for the others. The calling
     * thread works rather than waits: waking a parked thread takes a few tenths of a millisecond on a small machine,
     * which an interactive frame pays less often so (on mni-t1 interactive frames 6.2-6.5 -> 5.5-6.5 ms, MIP 52-55 -> 47-51).
     */
    private void onAll(int n, Runnable worker) {
        List<Future<?>> work = new ArrayList<>(n);
        for (int t = 1; t < n; t++) {
            work.add(pool.submit(worker));
        }
        try {
            worker.run();
        } finally {
            await(work);
        }
    }

    /** Rows per band of the interactive fill. */
    private static final int FILL_BAND = 32;

    /**
     * Waits for {@code work}, rethrowing what a task threw (an unchecked exception or an error as itself, a
     * checked one inside an {@link IllegalStateException}); an interrupt cancels the frame. Package-private
     * for the test of a task's fault, which no input to a render makes.
     */
    void await(List<? extends Future<?>> work) {
        for (Future<?> f : work) {
            try {
                f.get();
            } catch (InterruptedException e) {
                generation.incrementAndGet();
                Thread.currentThread().interrupt();
                throw new CancellationException("render interrupted");
            } catch (ExecutionException e) {
                Throwable c = e.getCause();
                if (c instanceof RuntimeException re) {
                    throw re;
                }
                if (c instanceof Error err) {
                    throw err;
                }
                throw new IllegalStateException(c);
            }
        }
    }

    /**
     * Stops the render in progress and the worker threads. A render whose tasks still wait in the pool's queue
     * (behind the tile of a render it superseded) throws {@link CancellationException} too: those tasks are
     * cancelled, as they will never run.
     */
    @Override
    public void close() {
        cancel();
        for (Runnable queued : pool.shutdownNow()) {
            if (queued instanceof Future<?> f) {
                f.cancel(false);
            }
        }
    }

    /** One thread's ray set-up: clips each pixel's ray to the volume and hands it to the ray function. */
    private static final class TileTracer {
        private final Frame f;
        private final int[] image;
        private final int jump;
        /** Where each ray may first take a sample that is not transparent, or null. */
        private final FirstHits hits;
        private final RayFunction function;
        private final Ray ray = new Ray();
        private final double[] dir = new double[3];
        private final double[] eye;
        private final double ex;
        private final double ey;
        private final double ez;
        private final double isx;
        private final double isy;
        private final double isz;
        private final float xMax;
        private final float yMax;
        private final float zMax;
        /** The clipping box: [0, n − 1] shrunk by {@link #INSET} on each axis longer than one voxel. */
        private final double loX;
        private final double loY;
        private final double loZ;
        private final double hiX;
        private final double hiY;
        private final double hiZ;
        /** Whether the clipping box's face on each axis (low, high) is a crop face, not the volume's own. */
        private final boolean cutLoX;
        private final boolean cutLoY;
        private final boolean cutLoZ;
        private final boolean cutHiX;
        private final boolean cutHiY;
        private final boolean cutHiZ;
        /** True if any face of the box is a crop face: only then does a ray ask which face it enters by. */
        private final boolean anyCut;
        /** The clipping plane: kept where a + b·t ≤ d along a ray, a = n·(eye − centre), b = n·dir; off if not {@link #clipOn}. */
        private final boolean clipOn;
        private final double clipA;
        private final double clipNx;
        private final double clipNy;
        private final double clipNz;
        private final double clipD;
        /**
         * The jitter fraction, 0 on a volume one voxel thick: every ray crosses such a sheet in a single
         * point (its one sample), which a shifted start would step past.
         */
        private final double jitter;

        TileTracer(Frame f, int[] image, int jump, FirstHits hits) {
            this.f = f;
            this.hits = hits;
            this.image = image;
            this.jump = jump;
            this.function = f.settings.mode().create(f);
            Volume v = f.volume;
            double[] o = v.origin();
            double[] s = v.spacing();
            this.eye = f.camera.eye();
            this.isx = 1 / s[0];
            this.isy = 1 / s[1];
            this.isz = 1 / s[2];
            // the eye in voxel coordinates
            this.ex = (eye[0] - o[0]) * isx;
            this.ey = (eye[1] - o[1]) * isy;
            this.ez = (eye[2] - o[2]) * isz;
            this.xMax = v.nx() - 1;
            this.yMax = v.ny() - 1;
            this.zMax = v.nz() - 1;
            // the volume shrunk by the inset, then cut to the crop box (a flat axis is not cropped)
            CropBox crop = f.settings.crop();
            this.loX = xMax > 0 ? Math.max(INSET, crop.x0() * xMax) : 0;
            this.loY = yMax > 0 ? Math.max(INSET, crop.y0() * yMax) : 0;
            this.loZ = zMax > 0 ? Math.max(INSET, crop.z0() * zMax) : 0;
            this.hiX = xMax > 0 ? Math.min(xMax - INSET, crop.x1() * xMax) : 0;
            this.hiY = yMax > 0 ? Math.min(yMax - INSET, crop.y1() * yMax) : 0;
            this.hiZ = zMax > 0 ? Math.min(zMax - INSET, crop.z1() * zMax) : 0;
            this.cutLoX = loX > INSET;
            this.cutLoY = loY > INSET;
            this.cutLoZ = loZ > INSET;
            this.cutHiX = xMax > 0 && hiX < xMax - INSET;
            this.cutHiY = yMax > 0 && hiY < yMax - INSET;
            this.cutHiZ = zMax > 0 && hiZ < zMax - INSET;
            this.anyCut = cutLoX || cutLoY || cutLoZ || cutHiX || cutHiY || cutHiZ;
            ClipPlane clip = f.settings.clip();
            this.clipOn = clip.enabled();
            this.clipNx = clip.nx();
            this.clipNy = clip.ny();
            this.clipNz = clip.nz();
            this.clipD = clip.d();
            // the eye relative to the box's centre, in world units along the grid's axes
            this.clipA = clipNx * (ex - 0.5 * xMax) * s[0] + clipNy * (ey - 0.5 * yMax) * s[1] + clipNz * (ez - 0.5 * zMax) * s[2];
            this.jitter = xMax > 0 && yMax > 0 && zMax > 0 ? f.settings.jitter() : 0;
        }

        void trace(int x0, int y0, int x1, int y1) {
            int w = f.width;
            int startY = (y0 + jump - 1) / jump * jump;
            int startX = (x0 + jump - 1) / jump * jump;
            for (int y = startY; y < y1; y += jump) {
                // the bounds of a row's traced pixels lie side by side
                int cell = hits != null ? hits.cell(startX, y) : 0;
                for (int x = startX; x < x1; x += jump, cell++) {
                    image[y * w + x] = tracePixel(x, y, cell);
                }
            }
        }

        /** The ray through pixel ({@code px}, {@code py}), whose bounds are {@code cell} of {@link #hits} (if any). */
        private int tracePixel(int px, int py, int cell) {
            if (hits != null && hits.missesAll(cell) && hits.blackWhenMissed()) {
                // the ray meets no block that is not empty: no sample of it shows, so it is what a ray of no samples gives
                return Pixels.argb(0, 0, 0);
            }
            f.camera.rayDirection(px, py, f.width, f.height, dir);
            // direction in voxel units per world unit of travel
            double vx = dir[0] * isx;
            double vy = dir[1] * isy;
            double vz = dir[2] * isz;
            double tNear = 0;
            double tFar = Double.POSITIVE_INFINITY;
            // which face the ray enters by: an axis (0, 1, 2) or 3 for the clipping plane, and whether it is a cut. Only
            // frames with a cut face ask which axis it is; each axis's order, tNear and tFar come from Math.min and max,
            // not branches. A branch whose side turns with the view is compiled out after the first frames' views, and
            // the first view to take it throws the compiled ray loop away. Math.min and max differ from comparisons
            // only in the sign of a zero (no operand is NaN), which no use of these tells apart
            int nearAxis = -1;
            boolean nearCut = false;
            // slab test against [0, n − 1] on each axis, in voxel coordinates
            double t0;
            double t1;
            // x
            if (vx != 0) {
                t0 = (loX - ex) / vx;
                t1 = (hiX - ex) / vx;
                double t = Math.min(t0, t1);
                t1 = Math.max(t0, t1);
                t0 = t;
                if (anyCut && t0 > tNear) {
                    nearAxis = 0;
                    nearCut = vx > 0 ? cutLoX : cutHiX;
                }
                tNear = Math.max(tNear, t0);
                tFar = Math.min(tFar, t1);
            } else if (ex < loX || ex > hiX) {
                return Pixels.argb(0, 0, 0);
            }
            if (vy != 0) {
                t0 = (loY - ey) / vy;
                t1 = (hiY - ey) / vy;
                double t = Math.min(t0, t1);
                t1 = Math.max(t0, t1);
                t0 = t;
                if (anyCut && t0 > tNear) {
                    nearAxis = 1;
                    nearCut = vy > 0 ? cutLoY : cutHiY;
                }
                tNear = Math.max(tNear, t0);
                tFar = Math.min(tFar, t1);
            } else if (ey < loY || ey > hiY) {
                return Pixels.argb(0, 0, 0);
            }
            if (vz != 0) {
                t0 = (loZ - ez) / vz;
                t1 = (hiZ - ez) / vz;
                double t = Math.min(t0, t1);
                t1 = Math.max(t0, t1);
                t0 = t;
                if (anyCut && t0 > tNear) {
                    nearAxis = 2;
                    nearCut = vz > 0 ? cutLoZ : cutHiZ;
                }
                tNear = Math.max(tNear, t0);
                tFar = Math.min(tFar, t1);
            } else if (ez < loZ || ez > hiZ) {
                return Pixels.argb(0, 0, 0);
            }
            if (clipOn) {
                double b = clipNx * dir[0] + clipNy * dir[1] + clipNz * dir[2];
                if (b == 0) {
                    if (clipA > clipD) {
                        return Pixels.argb(0, 0, 0);
                    }
                } else {
                    double t = (clipD - clipA) / b;
                    if (b > 0) {
                        tFar = t < tFar ? t : tFar;
                    } else if (t > tNear) {
                        tNear = t;
                        nearAxis = 3;
                        nearCut = true;
                    }
                }
            }
            if (!(tFar >= tNear)) {
                return Pixels.argb(0, 0, 0);
            }
            double step = f.step;
            double tStart = tNear;
            if (jitter > 0) {
                tStart += jitter * step * jitterFraction(px, py, f.settings.seed());
            }
            Ray r = ray;
            r.tEnter = tNear;
            r.tExit = tFar;
            r.dirX = dir[0];
            r.dirY = dir[1];
            r.dirZ = dir[2];
            r.cut = nearCut;
            if (nearCut) {
                // read only where the ray is cut
                r.cutNx = (float) (nearAxis == 3 ? clipNx : nearAxis == 0 ? 1 : 0);
                r.cutNy = (float) (nearAxis == 3 ? clipNy : nearAxis == 1 ? 1 : 0);
                r.cutNz = (float) (nearAxis == 3 ? clipNz : nearAxis == 2 ? 1 : 0);
            }
            r.samples = tFar >= tStart ? (int) Math.floor((tFar - tStart) / step) + 1 : 0;
            r.entry = (float) ((tNear - tStart) / step);
            r.exit = (float) ((tFar - tStart) / step);
            r.entryX = (float) Math.max(loX, Math.min(hiX, ex + tNear * vx));
            r.entryY = (float) Math.max(loY, Math.min(hiY, ey + tNear * vy));
            r.entryZ = (float) Math.max(loZ, Math.min(hiZ, ez + tNear * vz));
            r.exitX = (float) Math.max(loX, Math.min(hiX, ex + tFar * vx));
            r.exitY = (float) Math.max(loY, Math.min(hiY, ey + tFar * vy));
            r.exitZ = (float) Math.max(loZ, Math.min(hiZ, ez + tFar * vz));
            if (hits != null) {
                int all = r.samples;
                r.samples = hits.sampleCount(cell, tStart, step, all);
                r.firstSample = hits.firstSample(cell, tStart, step, r.samples);
                r.passedOver = r.firstSample > 0 || r.samples < all;
            } else {
                r.firstSample = 0;
                r.passedOver = false;
            }
            r.x0 = (float) (ex + tStart * vx);
            r.y0 = (float) (ey + tStart * vy);
            r.z0 = (float) (ez + tStart * vz);
            r.dx = (float) (step * vx);
            r.dy = (float) (step * vy);
            r.dz = (float) (step * vz);
            // on a flat axis the one sample lies on the sheet: exactly, not ±1e-16 off it (and so outside)
            if (xMax == 0) {
                r.x0 = 0f;
                r.dx = 0f;
            }
            if (yMax == 0) {
                r.y0 = 0f;
                r.dy = 0f;
            }
            if (zMax == 0) {
                r.z0 = 0f;
                r.dz = 0f;
            }
            return function.trace(r);
        }
    }

    /** A fixed hash of (x, y, seed) mapped to [0, 1): reproducible, independent of thread order. */
    static double jitterFraction(int x, int y, long seed) {
        long h = seed * 0x9E3779B97F4A7C15L + x * 0xBF58476D1CE4E5B9L + y * 0x94D049BB133111EBL;
        h ^= h >>> 31;
        h *= 0xD6E8FEB86659FD93L;
        h ^= h >>> 32;
        return (h >>> 11) * 0x1.0p-53;
    }
}
