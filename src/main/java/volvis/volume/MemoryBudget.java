package volvis.volume;

import java.util.function.LongSupplier;

/** Checks, before a large allocation, that the heap can hold it, so that a bad size fails with a message. */
public final class MemoryBudget {
    /** The largest number of elements a Java array may hold on common VMs. */
    public static final long MAX_ARRAY_LENGTH = Integer.MAX_VALUE - 8L;

    private MemoryBudget() {
    }

    /** Bytes the heap could still hand out, counting memory it has not claimed from the system yet. */
    public static long available() {
        Runtime rt = Runtime.getRuntime();
        return rt.maxMemory() - (rt.totalMemory() - rt.freeMemory());
    }

    /**
     * Returns null if {@code bytes} fit in the heap, otherwise a short reason such as
     * "needs 1.5 GB but the heap has 0.9 GB free".
     */
    public static String refusal(long bytes) {
        return refusal(bytes, MemoryBudget::available, System::gc);
    }

    /** {@link #refusal(long)} with the free heap read from {@code available} and collected by {@code collect}. */
    static String refusal(long bytes, LongSupplier available, Runnable collect) {
        long free = available.getAsLong();
        if (bytes <= free) {
            return null;
        }
        collect.run();
        free = available.getAsLong();
        if (bytes <= free) {
            return null;
        }
        return "needs " + formatBytes(bytes) + " but the heap has " + formatBytes(free) + " free (raise -Xmx)";
    }

    public static String formatBytes(long bytes) {
        if (bytes >= 1L << 30) {
            return String.format(java.util.Locale.ROOT, "%.1f GB", bytes / (double) (1L << 30));
        }
        if (bytes >= 1L << 20) {
            return String.format(java.util.Locale.ROOT, "%.1f MB", bytes / (double) (1L << 20));
        }
        return bytes + " bytes";
    }
}
