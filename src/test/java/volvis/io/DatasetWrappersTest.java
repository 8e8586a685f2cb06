package volvis.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import volvis.volume.DataType;
import volvis.volume.Grid;
import volvis.volume.Volume;

/**
 * The datasets that wrap another (the cache, the anatomical frame) pass on what the wrapped one says, and the
 * cache's limits (its byte budget, its entries) are met exactly, on a source whose reads the test counts.
 */
class DatasetWrappersTest {
    /** A dataset of {@code steps} steps of 2 x 2 x 2 voxels whose fields are {@code fields}, counting its reads. */
    private static final class Source implements Dataset {
        final Grid grid = Grid.of(new int[] {2, 2, 2}, new double[] {1, 1, 1}, new double[] {0, 0, 0});
        final List<FieldInfo> fields;
        final int steps;
        int reads;

        Source(int steps, String... fields) {
            this.steps = steps;
            this.fields = java.util.Arrays.stream(fields).map(f -> FieldInfo.scalar(f, DataType.FLOAT)).toList();
        }

        @Override
        public Path file() {
            return Path.of("source.vti");
        }

        @Override
        public String format() {
            return "vti";
        }

        @Override
        public Grid grid() {
            return grid;
        }

        @Override
        public List<FieldInfo> fields() {
            return fields;
        }

        @Override
        public double[] times() {
            double[] t = new double[steps];
            for (int s = 0; s < steps; s++) {
                t[s] = 0.5 * s;
            }
            return t;
        }

        @Override
        public String anatomicalFrame() {
            return "LPS";
        }

        /** Any step, even one past the last: the checks are the wrapper's. */
        @Override
        public Volume read(String field, int step, LoadProgress progress) {
            reads++;
            return new Volume(field + step, DataType.FLOAT, grid, new float[8]);
        }
    }

    private static void assertPassesOn(Dataset wrapped, Dataset d) {
        assertEquals(wrapped.file(), d.file());
        assertEquals(wrapped.format(), d.format());
        assertSame(wrapped.grid(), d.grid());
        assertSame(wrapped.fields(), d.fields());
        assertEquals(wrapped.steps(), d.steps());
        assertEquals(wrapped.defaultField(), d.defaultField());
    }

    @Test
    void theFirstFieldThatIsNotBookkeepingComesFirstAndTheFirstOfAllWhenAllAre() {
        assertEquals("rho", new Source(1, "vtkGhostType", "rho", "tev").defaultField());
        assertEquals("vtkValidPointMask", new Source(1, "vtkValidPointMask", "vtkGhostType").defaultField());
    }

    @Test
    void theWrappersPassOnTheWrappedDatasetsAnswers() throws Exception {
        Source s = new Source(3, "vtkGhostType", "rho");
        CachedDataset c = new CachedDataset(s);
        assertPassesOn(s, c);
        assertEquals("LPS", c.anatomicalFrame());
        Dataset framed = Dataset.withAnatomicalFrame(s, "RAS");
        assertPassesOn(s, framed);
        assertEquals("RAS", framed.anatomicalFrame(), "the frame given, not the wrapped one's");
        assertEquals("rho2", framed.read("rho", 2, LoadProgress.NONE).name());
        assertSame(s, Dataset.withAnatomicalFrame(s, null), "no frame: the dataset itself");
    }

    /** A source whose reads wait for {@link #release}, counting them; with {@link #fail} set, the next read fails. */
    private static final class HeldSource extends java.util.concurrent.atomic.AtomicInteger {
        final java.util.concurrent.CountDownLatch release = new java.util.concurrent.CountDownLatch(1);
        final java.util.concurrent.CountDownLatch entered = new java.util.concurrent.CountDownLatch(1);
        volatile boolean fail;

        Dataset dataset() {
            Source shape = new Source(3, "rho");
            return new Dataset() {
                @Override
                public Path file() {
                    return shape.file();
                }

                @Override
                public String format() {
                    return shape.format();
                }

                @Override
                public Grid grid() {
                    return shape.grid();
                }

                @Override
                public List<FieldInfo> fields() {
                    return shape.fields();
                }

                @Override
                public double[] times() {
                    return shape.times();
                }

                @Override
                public Volume read(String field, int step, LoadProgress progress) throws java.io.IOException {
                    incrementAndGet();
                    entered.countDown();
                    try {
                        release.await();
                    } catch (InterruptedException e) {
                        throw new java.io.InterruptedIOException("cancelled");
                    }
                    if (fail) {
                        fail = false;
                        throw new FileFormatException(file(), "the first read fails");
                    }
                    return shape.read(field, step, progress);
                }
            };
        }
    }

    /** Starts a read of step {@code step} of {@code c} on {@code pool}, and returns once it is held in {@code held}'s source. */
    private static java.util.concurrent.Future<Volume> firstRead(java.util.concurrent.ExecutorService pool, HeldSource held, CachedDataset c,
            int step) throws InterruptedException {
        var read = pool.submit(() -> c.read("rho", step, LoadProgress.NONE));
        assertTrue(held.entered.await(10, java.util.concurrent.TimeUnit.SECONDS), "the first read reached the source");
        return read;
    }

    /** A started thread that reads step {@code step} of {@code c} into {@code got}. */
    private static Thread asker(CachedDataset c, int step, LoadProgress progress, java.util.concurrent.atomic.AtomicReference<Volume> got) {
        Thread t = new Thread(() -> {
            try {
                got.set(c.read("rho", step, progress));
            } catch (java.io.IOException e) {
                throw new java.io.UncheckedIOException(e);
            }
        });
        t.start();
        return t;
    }

    /** Waits until {@code t} waits (parked in a read, or for one). */
    private static void awaitWaiting(Thread t) throws InterruptedException {
        long end = System.nanoTime() + 10_000_000_000L;
        while (t.getState() != Thread.State.WAITING && System.nanoTime() < end) {
            Thread.sleep(5);
        }
        assertEquals(Thread.State.WAITING, t.getState(), "the second thread waits");
    }

    @Test
    void twoThreadsAskingForTheSameStepShareOneRead() throws Exception {
        HeldSource held = new HeldSource();
        CachedDataset c = new CachedDataset(held.dataset(), 1000);
        java.util.concurrent.ExecutorService pool = java.util.concurrent.Executors.newFixedThreadPool(2);
        try {
            var ahead = firstRead(pool, held, c, 1);
            java.util.List<Double> progress = new java.util.concurrent.CopyOnWriteArrayList<>();
            java.util.concurrent.atomic.AtomicReference<Volume> got = new java.util.concurrent.atomic.AtomicReference<>();
            Thread asker = asker(c, 1, progress::add, got);
            // the second thread waits (for the first's read, or, were the read not shared, in the source's own), and
            // only then is the first read let go: a late second thread would find the cache and prove nothing
            awaitWaiting(asker);
            assertEquals(1, held.get(), "it waits without a read of its own");
            held.release.countDown();
            asker.join(10_000);
            assertSame(ahead.get(10, java.util.concurrent.TimeUnit.SECONDS), got.get());
            assertEquals(1, held.get(), "one read of the file");
            assertEquals(java.util.List.of(1.0), progress, "the waiter's progress ends at 1");
        } finally {
            pool.shutdownNow();
        }
    }

    @Test
    void aWaiterWhoseSharedReadFailsReadsTheStepItself() throws Exception {
        HeldSource held = new HeldSource();
        held.fail = true;
        CachedDataset c = new CachedDataset(held.dataset(), 1000);
        java.util.concurrent.ExecutorService pool = java.util.concurrent.Executors.newFixedThreadPool(2);
        try {
            var ahead = firstRead(pool, held, c, 2);
            java.util.concurrent.atomic.AtomicReference<Volume> got = new java.util.concurrent.atomic.AtomicReference<>();
            Thread asker = asker(c, 2, LoadProgress.NONE, got);
            // the first read is let go only once the second waits for it: a second that came late would read alone
            awaitWaiting(asker);
            assertEquals(1, held.get(), "the second waits for the first's read");
            held.release.countDown();
            // the first read fails, and says so; the waiter then reads the step itself, and that read succeeds
            var first = assertThrows(java.util.concurrent.ExecutionException.class, () -> ahead.get(10, java.util.concurrent.TimeUnit.SECONDS));
            assertEquals(Path.of("source.vti") + ": the first read fails", first.getCause().getMessage());
            asker.join(10_000);
            assertEquals("rho2", got.get().name());
            assertEquals(2, held.get(), "the waiter read again");
            assertTrue(c.isCached("rho", 2));
        } finally {
            pool.shutdownNow();
        }
    }

    @Test
    void aWaiterInterruptedWhileItWaitsIsCancelledAndKeepsItsInterrupt() throws Exception {
        HeldSource held = new HeldSource();
        CachedDataset c = new CachedDataset(held.dataset(), 1000);
        java.util.concurrent.ExecutorService pool = java.util.concurrent.Executors.newFixedThreadPool(1);
        try {
            var ahead = firstRead(pool, held, c, 0);
            java.util.concurrent.atomic.AtomicReference<Throwable> thrown = new java.util.concurrent.atomic.AtomicReference<>();
            java.util.concurrent.atomic.AtomicBoolean flag = new java.util.concurrent.atomic.AtomicBoolean();
            Thread waiter = new Thread(() -> {
                try {
                    c.read("rho", 0, LoadProgress.NONE);
                } catch (java.io.IOException e) {
                    thrown.set(e);
                    flag.set(Thread.currentThread().isInterrupted());
                }
            });
            waiter.start();
            Thread.sleep(100);
            waiter.interrupt();
            waiter.join(10_000);
            assertTrue(thrown.get() instanceof java.io.InterruptedIOException, String.valueOf(thrown.get()));
            assertTrue(flag.get(), "the interrupt is kept");
            held.release.countDown();
            assertEquals("rho0", ahead.get(10, java.util.concurrent.TimeUnit.SECONDS).name(), "the read it waited for goes on");
        } finally {
            pool.shutdownNow();
        }
    }

    @Test
    void theDefaultBudgetIsASixthOfTheHeap() {
        assertEquals(1000, CachedDataset.defaultBudget(6000));
        assertEquals(1000, CachedDataset.defaultBudget(6005));
    }

    @Test
    void theCacheReadsEveryStepFromTheFirstToTheLastAndNoneBeyond() throws Exception {
        Source s = new Source(2, "rho");
        CachedDataset c = new CachedDataset(s, 1000);
        assertEquals("rho0", c.read("rho", 0, LoadProgress.NONE).name());
        assertEquals("rho1", c.read("rho", 1, LoadProgress.NONE).name());
        assertEquals(2, s.reads);
        for (int step : new int[] {-1, 2}) {
            FileFormatException e = assertThrows(FileFormatException.class, () -> c.read("rho", step, LoadProgress.NONE));
            assertEquals(Path.of("source.vti") + ": no time step " + step + " (steps 0 to 1)", e.getMessage());
        }
        assertEquals(2, s.reads, "a step that is not there is not asked of the source");
    }

    @Test
    void aVolumeOfExactlyTheBudgetIsKeptAndTwoThatFillItExactlyAreBoth() throws Exception {
        // a step is 8 float voxels, 32 bytes
        Source s = new Source(4, "rho");
        CachedDataset one = new CachedDataset(s, 32);
        Volume v = one.read("rho", 0, LoadProgress.NONE);
        assertTrue(one.isCached("rho", 0), "32 bytes in a budget of 32");
        assertSame(v, one.read("rho", 0, LoadProgress.NONE));
        assertEquals(1, s.reads, "read once");
        CachedDataset smaller = new CachedDataset(s, 31);
        smaller.read("rho", 0, LoadProgress.NONE);
        assertFalse(smaller.isCached("rho", 0), "32 bytes in a budget of 31");
        CachedDataset two = new CachedDataset(s, 64);
        two.read("rho", 0, LoadProgress.NONE);
        two.read("rho", 1, LoadProgress.NONE);
        assertTrue(two.isCached("rho", 0) && two.isCached("rho", 1), "64 bytes in a budget of 64");
        two.read("rho", 2, LoadProgress.NONE);
        assertTrue(!two.isCached("rho", 0) && two.isCached("rho", 1) && two.isCached("rho", 2), "the oldest made room");
    }

    @Test
    void theCacheHoldsAtMostItsEntriesDroppingTheLeastRecentlyUsed() throws Exception {
        int n = CachedDataset.MAX_ENTRIES;
        Source s = new Source(n + 1, "rho");
        CachedDataset c = new CachedDataset(s, 1 << 20);
        for (int step = 0; step < n; step++) {
            c.read("rho", step, LoadProgress.NONE);
        }
        for (int step = 0; step < n; step++) {
            assertTrue(c.isCached("rho", step), n + " entries all held: step " + step);
        }
        c.read("rho", 0, LoadProgress.NONE);
        c.read("rho", n, LoadProgress.NONE);
        assertTrue(c.isCached("rho", 0), "used again just before");
        assertFalse(c.isCached("rho", 1), "the least recently used went");
        assertTrue(c.isCached("rho", n));
    }
}
