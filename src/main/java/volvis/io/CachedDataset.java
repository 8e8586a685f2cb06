package volvis.io;

import java.io.IOException;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ExecutionException;
import volvis.volume.Grid;
import volvis.volume.Volume;

/**
 * A dataset that keeps the volumes it read most recently, so that stepping back and forth through a
 * series, or switching between fields, does not read the same file twice.
 *
 * <p>Memory: a field of a step costs 4 bytes a voxel (a 300³ float field of the contest runs is
 * 108 MB), plus what the window derives from it (gradient, histograms), which the window keeps
 * itself. The cache holds at most {@link #MAX_ENTRIES} volumes and at most a byte budget, by default
 * a sixth of the heap (the contest field: four steps in a 3 GB heap); the least recently used goes
 * first. A volume larger than the budget is read and handed out but not kept.
 */
public final class CachedDataset implements Dataset {
    static final int MAX_ENTRIES = 8;

    private final Dataset source;
    private final long budgetBytes;
    private final LinkedHashMap<String, Volume> cache = new LinkedHashMap<>(16, 0.75f, true);
    private long heldBytes;
    /** The reads under way, by key: a second thread asking for the same step waits for the first's. */
    private final Map<String, CompletableFuture<Volume>> reading = new HashMap<>();

    public CachedDataset(Dataset source) {
        this(source, defaultBudget(Runtime.getRuntime().maxMemory()));
    }

    /** The budget of a cache in a heap of at most {@code maxHeap} bytes: a sixth of it. */
    static long defaultBudget(long maxHeap) {
        return maxHeap / 6;
    }

    public CachedDataset(Dataset source, long budgetBytes) {
        this.source = source;
        this.budgetBytes = budgetBytes;
    }

    @Override
    public Path file() {
        return source.file();
    }

    @Override
    public String format() {
        return source.format();
    }

    @Override
    public Grid grid() {
        return source.grid();
    }

    @Override
    public List<FieldInfo> fields() {
        return source.fields();
    }

    @Override
    public double[] times() {
        return source.times();
    }

    @Override
    public String defaultField() {
        return source.defaultField();
    }

    @Override
    public String anatomicalFrame() {
        return source.anatomicalFrame();
    }

    /** True if field {@code field} of step {@code step} is held, so that {@link #read} returns at once. */
    public synchronized boolean isCached(String field, int step) {
        return cache.containsKey(key(field, step));
    }

    /**
     * Field {@code field} of step {@code step}: from the cache, or from the read of it that another thread has under
     * way (the window's read-ahead of the next step, when the player asks for that step before it is done), or read
     * now. A read that another thread waits for and that fails or is cancelled is made again by the waiter.
     */
    @Override
    public Volume read(String field, int step, LoadProgress progress) throws IOException {
        // a null field is no field here ("no field 'null'"), as before; lacks would take it for the default
        String lacking = lacks(String.valueOf(field), step);
        if (lacking != null) {
            throw new FileFormatException(file(), lacking);
        }
        String k = key(field, step);
        while (true) {
            CompletableFuture<Volume> theirs;
            CompletableFuture<Volume> mine = null;
            synchronized (this) {
                Volume v = cache.get(k);
                if (v != null) {
                    progress.update(1);
                    return v;
                }
                theirs = reading.get(k);
                if (theirs == null) {
                    mine = new CompletableFuture<>();
                    reading.put(k, mine);
                }
            }
            if (mine == null) {
                try {
                    Volume v = theirs.get();
                    progress.update(1);
                    return v;
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                    throw new java.io.InterruptedIOException("load cancelled");
                } catch (ExecutionException e) {
                    continue; // their read failed or was cancelled: this thread reads the step itself
                }
            }
            try {
                Volume v = source.read(field, step, progress);
                put(k, v);
                mine.complete(v);
                return v;
            } catch (IOException | RuntimeException | Error e) {
                mine.completeExceptionally(e);
                throw e;
            } finally {
                synchronized (this) {
                    reading.remove(k, mine);
                }
            }
        }
    }

    private synchronized void put(String k, Volume v) {
        long bytes = 4 * v.voxelCount();
        if (bytes > budgetBytes || cache.containsKey(k)) {
            return;
        }
        cache.put(k, v);
        heldBytes += bytes;
        Iterator<Map.Entry<String, Volume>> it = cache.entrySet().iterator();
        while ((heldBytes > budgetBytes || cache.size() > MAX_ENTRIES) && it.hasNext()) {
            Map.Entry<String, Volume> e = it.next();
            if (e.getKey().equals(k)) {
                continue;
            }
            heldBytes -= 4 * e.getValue().voxelCount();
            it.remove();
        }
    }

    private static String key(String field, int step) {
        return step + "\u0000" + field;
    }
}
