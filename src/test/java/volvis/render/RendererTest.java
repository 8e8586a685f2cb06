package volvis.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Map;
import java.util.concurrent.CancellationException;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.FutureTask;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import volvis.tf.TransferFunction;
import volvis.volume.DataType;
import volvis.volume.Phantoms;
import volvis.volume.Volume;

class RendererTest {
    private static final Volume HEAD = Phantoms.sheppLoganHead(48);
    /** The head over a background that rises along x, so that every mode, a minimum along the ray too, shows something. */
    private static final Volume HEAD_ON_A_RAMP = onARamp(HEAD);

    private static Volume onARamp(Volume v) {
        float[] out = v.values().clone();
        float rise = 0.1f * (v.max() - v.min());
        for (int p = 0; p < out.length; p++) {
            out[p] += rise * (p % v.nx()) / (v.nx() - 1);
        }
        return new Volume("head on a ramp", v.type(), v.grid(), out);
    }

    @Test
    void mipOfASingleBrightVoxelShowsItsValueWhereTheCameraProjectsIt() {
        int n = 21;
        float[] vals = new float[n * n * n];
        int bi = 13;
        int bj = 7;
        int bk = 10;
        vals[bi + n * (bj + n * bk)] = 180;
        Volume v = new Volume("dot", DataType.FLOAT, new int[] {n, n, n}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, vals);
        Scene scene = RenderTestSupport.scene(v, TransferFunction.greyRamp(0, 255), false);
        RenderSettings s = RenderSettings.builder().mode(RenderMode.MIP).interpolation(Interpolation.NEAREST)
                .colourMap(ColourMap.TRANSFER_FUNCTION).step(0.25).build();
        for (double az : new double[] {0, 35, 120}) {
            Camera cam = Camera.resetFor(v, az, 15, 1);
            try (RaycastRenderer r = new RaycastRenderer(2)) {
                int size = 101;
                RenderResult img = r.render(scene, cam, size, size, s);
                int best = -1;
                int bx = -1;
                int by = -1;
                for (int y = 0; y < size; y++) {
                    for (int x = 0; x < size; x++) {
                        int g = Pixels.green(img.pixel(x, y));
                        if (g > best) {
                            best = g;
                            bx = x;
                            by = y;
                        }
                    }
                }
                assertEquals(180, best, "brightest pixel at azimuth " + az);
                double[] p = cam.project(new double[] {bi, bj, bk}, size, size);
                // the brightest pixels form the voxel's footprint (one voxel wide); its centre is the projection
                double sx = 0;
                double sy = 0;
                int count = 0;
                for (int y = 0; y < size; y++) {
                    for (int x = 0; x < size; x++) {
                        if (Pixels.green(img.pixel(x, y)) == 180) {
                            sx += x + 0.5;
                            sy += y + 0.5;
                            count++;
                        }
                    }
                }
                assertEquals(p[0], sx / count, 1.0, "x at azimuth " + az);
                assertEquals(p[1], sy / count, 1.0, "y at azimuth " + az);
                assertTrue(Math.abs(bx + 0.5 - p[0]) < 4 && Math.abs(by + 0.5 - p[1]) < 4);
            }
        }
    }

    @Test
    void multiThreadedEqualsSingleThreadedPixelForPixelInEveryMode() {
        Scene scene = RenderTestSupport.scene(HEAD_ON_A_RAMP, TransferFunction.defaultFor(HEAD_ON_A_RAMP), true);
        try (RaycastRenderer one = new RaycastRenderer(1); RaycastRenderer three = new RaycastRenderer(3)) {
            for (RenderMode m : RenderMode.values()) {
                for (Interpolation in : Interpolation.values()) {
                    RenderSettings s = RenderSettings.builder().mode(m).interpolation(in).shading(true).jitter(0.5).build();
                    Camera cam = Camera.resetFor(HEAD, 40, 25, 1.5);
                    RenderResult a = one.render(scene, cam, 90, 60, s);
                    RenderResult b = three.render(scene, cam, 90, 60, s);
                    assertArrayEquals(a.argb(), b.argb(), m.label() + " " + in);
                    assertTrue(distinctColours(a.argb()) > 10, m.label() + " " + in + " shows something");
                }
            }
        }
    }

    private static long distinctColours(int[] px) {
        return java.util.Arrays.stream(px).distinct().count();
    }

    @Test
    void everyModeGivesADifferentImage() {
        Scene scene = RenderTestSupport.scene(HEAD, TransferFunction.defaultFor(HEAD), true);
        try (RaycastRenderer r = new RaycastRenderer(2)) {
            Camera cam = Camera.resetFor(HEAD, 0, 0, 1);
            RenderResult[] imgs = new RenderResult[RenderMode.values().length];
            for (RenderMode m : RenderMode.values()) {
                imgs[m.ordinal()] = r.render(scene, cam, 48, 48, RenderSettings.builder().mode(m).build());
            }
            for (int i = 0; i < imgs.length; i++) {
                for (int j = i + 1; j < imgs.length; j++) {
                    assertFalse(java.util.Arrays.equals(imgs[i].argb(), imgs[j].argb()), i + " vs " + j);
                }
            }
        }
    }

    @Test
    void jitterIsReproducibleAndChangesTheImage() {
        Scene scene = RenderTestSupport.scene(HEAD, TransferFunction.defaultFor(HEAD), false);
        try (RaycastRenderer r = new RaycastRenderer(2)) {
            Camera cam = Camera.resetFor(HEAD, 10, 10, 1);
            RenderSettings s = RenderSettings.builder().step(1.0).build();
            RenderResult plain = r.render(scene, cam, 64, 64, s);
            RenderResult j1 = r.render(scene, cam, 64, 64, s.toBuilder().jitter(1).build());
            RenderResult j2 = r.render(scene, cam, 64, 64, s.toBuilder().jitter(1).build());
            assertArrayEquals(j1.argb(), j2.argb());
            assertFalse(java.util.Arrays.equals(plain.argb(), j1.argb()));
        }
        for (int i = 0; i < 1000; i++) {
            double f = RaycastRenderer.jitterFraction(i % 37, i / 37, 1);
            assertTrue(f >= 0 && f < 1);
        }
        assertNotEquals(RaycastRenderer.jitterFraction(3, 4, 1), RaycastRenderer.jitterFraction(4, 3, 1));
    }

    @Test
    void interactiveModeTracesEveryKthPixelAndInterpolatesTheRest() {
        Scene scene = RenderTestSupport.scene(HEAD, TransferFunction.defaultFor(HEAD), false);
        try (RaycastRenderer r = new RaycastRenderer(2)) {
            Camera cam = Camera.resetFor(HEAD, 0, 0, 1);
            RenderSettings s = RenderSettings.builder().mode(RenderMode.MIP).build();
            RenderResult full = r.render(scene, cam, 70, 70, s);
            RenderResult k1 = r.render(scene, cam, 70, 70, s.toBuilder().interactive(true).jump(1).build());
            assertArrayEquals(full.argb(), k1.argb(), "k = 1 is full quality");
            int k = 3;
            RenderResult fast = r.render(scene, cam, 70, 70, s.toBuilder().interactive(true).jump(k).build());
            assertTrue(fast.interactive());
            int off = 0;
            for (int y = 0; y < 70; y++) {
                for (int x = 0; x < 70; x++) {
                    if (x % k == 0 && y % k == 0) {
                        assertEquals(full.pixel(x, y), fast.pixel(x, y), "traced pixel " + x + ", " + y);
                    } else if (full.pixel(x, y) != fast.pixel(x, y)) {
                        off++;
                    }
                }
            }
            assertTrue(off > 0, "interpolated pixels differ somewhere from traced ones");
            // between two traced pixels of a row, an interpolated pixel lies between their values
            int a = Pixels.green(fast.pixel(33, 33));
            int b = Pixels.green(fast.pixel(36, 33));
            int mid = Pixels.green(fast.pixel(34, 33));
            assertTrue(mid >= Math.min(a, b) && mid <= Math.max(a, b));
        }
    }

    @Test
    void aCancelledRenderStopsAndANewOneSupersedesTheOld() throws Exception {
        Volume big = Phantoms.sheppLoganHead(96);
        Scene scene = RenderTestSupport.scene(big, TransferFunction.defaultFor(big), true);
        RenderSettings slow = RenderSettings.builder().mode(RenderMode.TF2D).shading(true).step(0.05).earlyTermination(1.0).build();
        ExecutorService ex = Executors.newSingleThreadExecutor();
        try (RaycastRenderer r = new RaycastRenderer(2)) {
            CountDownLatch started = new CountDownLatch(1);
            Future<RenderResult> f = ex.submit(() -> {
                started.countDown();
                return r.render(scene, Camera.resetFor(big, 0, 0, 1), 1024, 1024, slow);
            });
            started.await();
            Thread.sleep(200);
            r.cancel();
            java.util.concurrent.ExecutionException e = assertThrows(java.util.concurrent.ExecutionException.class,
                    () -> f.get(60, TimeUnit.SECONDS));
            assertTrue(e.getCause() instanceof CancellationException, String.valueOf(e.getCause()));
            // superseding: a second render started while the first runs makes the first throw
            Future<RenderResult> first = ex.submit(() -> r.render(scene, Camera.resetFor(big, 0, 0, 1), 1024, 1024, slow));
            Thread.sleep(200);
            RenderResult second = r.render(scene, Camera.resetFor(big, 0, 0, 1), 32, 32, RenderSettings.defaults());
            assertEquals(32, second.width());
            java.util.concurrent.ExecutionException e2 = assertThrows(java.util.concurrent.ExecutionException.class,
                    () -> first.get(60, TimeUnit.SECONDS));
            assertTrue(e2.getCause() instanceof CancellationException);
        } finally {
            ex.shutdownNow();
        }
    }

    /**
     * close() while a frame renders on another thread ends that render as a cancel does, at its next tile,
     * with a CancellationException, instead of letting its workers finish the frame (a 512 x 512 frame of
     * the 2D mode at a step of 0.05 voxel, seconds of work on one thread). The close comes once the render
     * waits for its workers, all its tasks handed to them.
     */
    @Test
    void closingTheRendererCancelsTheRenderInProgress() throws Exception {
        Volume big = Phantoms.sheppLoganHead(96);
        Scene scene = RenderTestSupport.scene(big, TransferFunction.defaultFor(big), true);
        RenderSettings slow = RenderSettings.builder().mode(RenderMode.TF2D).shading(true).step(0.05).earlyTermination(1.0).build();
        try (RaycastRenderer r = new RaycastRenderer(1)) {
            FutureTask<RenderResult> render = new FutureTask<>(() -> r.render(scene, Camera.resetFor(big, 0, 0, 1), 512, 512, slow));
            Thread caller = new Thread(render, "closing-test-render");
            caller.setDaemon(true);
            caller.start();
            long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(60);
            while (!waitsForWorkers(caller) && !render.isDone() && System.nanoTime() < deadline) {
                Thread.sleep(2);
            }
            assertTrue(waitsForWorkers(caller), "the render is under way");
            r.close();
            java.util.concurrent.ExecutionException e = assertThrows(java.util.concurrent.ExecutionException.class,
                    () -> render.get(60, TimeUnit.SECONDS));
            assertTrue(e.getCause() instanceof CancellationException, String.valueOf(e.getCause()));
        }
    }

    /** True if {@code t} is inside a render: tracing its share of the tiles, or waiting for the workers' shares. */
    private static boolean waitsForWorkers(Thread t) {
        for (StackTraceElement e : t.getStackTrace()) {
            if (e.getClassName().equals(RaycastRenderer.class.getName()) && e.getMethodName().equals("await")
                    || e.getClassName().equals(RaycastRenderer.class.getName() + "$TileTracer")) {
                return true;
            }
        }
        return false;
    }

    /**
     * A task's fault reaches the caller of a render as itself: an unchecked exception or an error unwrapped
     * from the ExecutionException, a checked exception (which a task cannot throw, but a future may hold)
     * inside an IllegalStateException.
     */
    @Test
    void aFaultInAWorkerIsRethrownAsItself() {
        try (RaycastRenderer r = new RaycastRenderer(1)) {
            RuntimeException unchecked = new IllegalArgumentException("a fault in a ray function");
            assertSame(unchecked, assertThrows(IllegalArgumentException.class,
                    () -> r.await(List.of(CompletableFuture.completedFuture(null), CompletableFuture.failedFuture(unchecked)))));
            Error error = new OutOfMemoryError("a worker's scratch arrays");
            assertSame(error, assertThrows(OutOfMemoryError.class, () -> r.await(List.of(CompletableFuture.failedFuture(error)))));
            Exception checked = new java.io.IOException("a checked fault");
            assertSame(checked, assertThrows(IllegalStateException.class,
                    () -> r.await(List.of(CompletableFuture.failedFuture(checked)))).getCause());
        }
    }

    /**
     * close() also ends a render whose tasks still wait in the pool's queue (a renderer of two threads has one worker,
     * still busy with a tile of the render this one superseded): the render throws a CancellationException instead of
     * waiting for ever for tasks that will never run. The superseded render is two slow tiles, one for its caller and
     * one for the worker: a 64 x 32 view from a corner inside the volume along its diagonal, every ray over 10^4
     * samples long (a tile takes about a second).
     */
    @Test
    void closingTheRendererCancelsARenderWhoseTasksAreStillQueued() throws Exception {
        Volume v = RenderTestSupport.constant(16, 100);
        // faint everywhere: no block is passed over and no ray stops early
        Scene scene = RenderTestSupport.scene(v, RenderTestSupport.flat(1, 1, 1, 1e-4), false);
        Camera inside = Camera.lookAt(new double[] {0.5, 0.5, 0.5}, new double[] {15, 15, 15}, new double[] {0, 1, 0}, 30, 1);
        // rays of some 25 world units at a step of 2e-3
        RenderSettings slow = RenderSettings.builder().mode(RenderMode.COMPOSITE).step(2e-3).build();
        try (RaycastRenderer r = new RaycastRenderer(2)) {
            FutureTask<RenderResult> first = new FutureTask<>(() -> r.render(scene, inside, 64, 32, slow));
            FutureTask<RenderResult> second = new FutureTask<>(() -> r.render(scene, Camera.resetFor(v, 0, 0, 1), 8, 8, RenderSettings.defaults()));
            Thread a = new Thread(first, "superseded-render");
            Thread b = new Thread(second, "queued-render");
            a.setDaemon(true);
            b.setDaemon(true);
            a.start();
            awaitWaitingForWorkers(a);
            // the worker must be inside the slow tile before the second render supersedes the first: a task
            // that starts after that returns at once, and the second render would then run instead of queueing
            awaitTracing();
            b.start();
            awaitWaitingForWorkers(b);
            r.close();
            for (FutureTask<RenderResult> f : List.of(first, second)) {
                java.util.concurrent.ExecutionException e = assertThrows(java.util.concurrent.ExecutionException.class,
                        () -> f.get(120, TimeUnit.SECONDS), f == first ? "the superseded render ends" : "the queued render ends");
                assertTrue(e.getCause() instanceof CancellationException, (f == first ? "superseded: " : "queued: ") + e.getCause());
            }
        }
    }

    /** Waits until a render worker is inside a tile (no other render runs in this test JVM meanwhile). */
    private static void awaitTracing() throws InterruptedException {
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(60);
        while (System.nanoTime() < deadline) {
            for (Map.Entry<Thread, StackTraceElement[]> e : Thread.getAllStackTraces().entrySet()) {
                if (e.getKey().getName().startsWith("volvis-render-") && java.util.Arrays.stream(e.getValue())
                        .anyMatch(f -> f.getClassName().equals(RaycastRenderer.class.getName() + "$TileTracer"))) {
                    return;
                }
            }
            Thread.sleep(2);
        }
        throw new AssertionError("no render worker reached its tile");
    }

    private static void awaitWaitingForWorkers(Thread t) throws InterruptedException {
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(60);
        while (!waitsForWorkers(t) && t.isAlive() && System.nanoTime() < deadline) {
            Thread.sleep(2);
        }
        assertTrue(waitsForWorkers(t), t.getName() + " is under way");
    }
}
