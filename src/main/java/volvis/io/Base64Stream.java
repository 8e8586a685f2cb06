package volvis.io;

import java.io.IOException;

/**
 * Base64 text decoded as a stream of bytes, read from a {@link CharSource} a chunk at a time.
 * Whitespace is skipped, and padding may end any group of four characters, not only the last: VTK
 * encodes a compressed array's header and its blocks as two base64 runs, each padded, written one
 * after the other. A character outside the alphabet is an {@link IOException} saying where.
 */
final class Base64Stream extends BulkInputStream {
    /** Characters, a chunk at a time; -1 at the end. */
    interface CharSource {
        int read(char[] buf) throws IOException;
    }

    private static final int[] VALUE = new int[128];

    static {
        java.util.Arrays.fill(VALUE, -1);
        String alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
        for (int i = 0; i < alphabet.length(); i++) {
            VALUE[alphabet.charAt(i)] = i;
        }
    }

    private final CharSource source;
    private final char[] chars = new char[1 << 16];
    private int charPos;
    private int charEnd;
    private long consumed;
    private final int[] quartet = new int[4];
    private final byte[] out = new byte[3];
    private int outPos;
    private int outEnd;
    private boolean ended;

    Base64Stream(CharSource source) {
        this.source = source;
    }

    /** Base64 of a string, for small headers and tests. */
    static Base64Stream of(CharSequence s) {
        int[] at = {0};
        return new Base64Stream(buf -> {
            if (at[0] >= s.length()) {
                return -1;
            }
            int n = Math.min(buf.length, s.length() - at[0]);
            for (int i = 0; i < n; i++) {
                buf[i] = s.charAt(at[0] + i);
            }
            at[0] += n;
            return n;
        });
    }

    private int nextChar() throws IOException {
        while (true) {
            if (charPos == charEnd) {
                int n = source.read(chars);
                if (n < 0) {
                    return -1;
                }
                charPos = 0;
                charEnd = n;
                continue;
            }
            char c = chars[charPos++];
            consumed++;
            if (c != ' ' && c != '\n' && c != '\r' && c != '\t') {
                return c;
            }
        }
    }

    /** Decodes the next group of four characters into {@link #out}; false at the end of the text. */
    private boolean fill() throws IOException {
        int pad = 0;
        for (int i = 0; i < 4; i++) {
            int c = nextChar();
            if (c < 0) {
                if (i == 0) {
                    return false;
                }
                throw new IOException("base64 text ends inside a group of four characters");
            }
            if (c == '=') {
                if (i < 2) {
                    throw new IOException("misplaced base64 padding at character " + consumed);
                }
                pad++;
                quartet[i] = 0;
                continue;
            }
            int v = c < 128 ? VALUE[c] : -1;
            if (v < 0 || pad > 0) {
                throw new IOException("not base64: '" + (c < 32 || c >= 127 ? String.format("\\u%04x", c) : String.valueOf((char) c))
                        + "' at character " + consumed);
            }
            quartet[i] = v;
        }
        int bits = quartet[0] << 18 | quartet[1] << 12 | quartet[2] << 6 | quartet[3];
        out[0] = (byte) (bits >> 16);
        out[1] = (byte) (bits >> 8);
        out[2] = (byte) bits;
        outPos = 0;
        outEnd = 3 - pad;
        return true;
    }

    @Override
    public int read(byte[] b, int off, int len) throws IOException {
        if (len == 0) {
            return 0;
        }
        int n = 0;
        while (n < len) {
            if (outPos == outEnd) {
                if (ended || !fill()) {
                    ended = true;
                    break;
                }
            }
            int k = Math.min(len - n, outEnd - outPos);
            System.arraycopy(out, outPos, b, off + n, k);
            outPos += k;
            n += k;
        }
        return n == 0 ? -1 : n;
    }
}
