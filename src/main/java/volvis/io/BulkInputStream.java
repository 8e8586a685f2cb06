package volvis.io;

import java.io.IOException;
import java.io.InputStream;

/**
 * A stream that reads in bulk: subclasses implement {@link #read(byte[], int, int)} only, and the
 * single-byte {@link #read()} that {@link InputStream} also asks for is that bulk read of one byte.
 * The readers' decoders read in bulk; a caller reading byte by byte gets the same bytes.
 */
abstract class BulkInputStream extends InputStream {
    @Override
    public final int read() throws IOException {
        byte[] one = new byte[1];
        return read(one, 0, 1) < 0 ? -1 : one[0] & 0xFF;
    }

    @Override
    public abstract int read(byte[] b, int off, int len) throws IOException;
}
