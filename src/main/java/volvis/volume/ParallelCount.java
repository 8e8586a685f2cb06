package volvis.volume;

import java.util.stream.IntStream;

/**
 * Counting into bins on all cores: the items are cut into chunks of {@link #CHUNK}, each chunk counts
 * into its own array, and the arrays are summed. Counts are integers, so the result is the same as a
 * count on one thread, in any order.
 */
final class ParallelCount {
    /** Items per chunk: large enough that a chunk's own array (up to a few hundred kB) costs little. */
    static final int CHUNK = 1 << 20;

    private ParallelCount() {
    }

    /** Counts items {@code from} (inclusive) to {@code to} (exclusive) into {@code counts}. */
    interface Counter {
        void count(int from, int to, long[] counts);
    }

    /** The counts of items 0 to {@code n} in {@code bins} bins, as {@code counter} bins them. */
    static long[] count(int n, int bins, Counter counter) {
        int chunks = (int) ((n + (long) CHUNK - 1) / CHUNK);
        if (chunks <= 1) {
            long[] counts = new long[bins];
            counter.count(0, n, counts);
            return counts;
        }
        return IntStream.range(0, chunks).parallel().mapToObj(c -> {
            long[] counts = new long[bins];
            counter.count(c * CHUNK, (int) Math.min(n, (long) (c + 1) * CHUNK), counts);
            return counts;
        }).reduce((a, b) -> {
            for (int i = 0; i < a.length; i++) {
                a[i] += b[i];
            }
            return a;
        }).orElseGet(() -> new long[bins]);
    }
}
