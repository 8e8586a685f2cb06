package volvis.io;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.io.IOException;
import java.util.Base64;
import java.util.Random;
import org.junit.jupiter.api.Test;

/** VTK's base64 text, decoded as a stream: against the JDK's decoder, with VTK's habits and the faults named. */
class Base64StreamTest {
    private static byte[] all(Base64Stream in) throws IOException {
        return in.readAllBytes();
    }

    @Test
    void decodesWhatTheJdkEncodesAtEveryLengthAndReadSize() throws IOException {
        Random rnd = new Random(9);
        for (int n = 0; n < 40; n++) {
            byte[] data = new byte[n];
            rnd.nextBytes(data);
            String text = Base64.getEncoder().encodeToString(data);
            assertArrayEquals(data, all(Base64Stream.of(text)), n + " bytes");
            // one byte at a time, and through read(byte[]) of odd sizes
            Base64Stream one = Base64Stream.of(text);
            for (int i = 0; i < n; i++) {
                assertEquals(data[i] & 0xFF, one.read(), n + " bytes, byte " + i);
            }
            assertEquals(-1, one.read());
            Base64Stream chunks = Base64Stream.of(text);
            byte[] got = new byte[n];
            int at = 0;
            while (at < n) {
                int r = chunks.read(got, at, Math.min(5, n - at));
                at += r;
            }
            assertArrayEquals(data, got);
            assertEquals(-1, chunks.read(new byte[4], 0, 4));
            assertEquals(0, chunks.read(new byte[4], 0, 0));
        }
    }

    @Test
    void aSourceGivingFewCharactersAtATimeOrNoneAtTimesDecodesTheSame() throws IOException {
        byte[] data = new byte[1000];
        new Random(4).nextBytes(data);
        String text = Base64.getMimeEncoder().encodeToString(data);
        int[] at = {0};
        int[] calls = {0};
        Base64Stream in = new Base64Stream(buf -> {
            if (at[0] == text.length()) {
                return -1;
            }
            if (++calls[0] % 3 == 0) {
                return 0;
            }
            int n = Math.min(7, text.length() - at[0]);
            text.getChars(at[0], at[0] + n, buf, 0);
            at[0] += n;
            return n;
        });
        assertArrayEquals(data, all(in));
    }

    @Test
    void textLongerThanOneChunkOfCharactersDecodesWhole() throws IOException {
        byte[] data = new byte[200_000];
        new Random(1).nextBytes(data);
        assertArrayEquals(data, all(Base64Stream.of(Base64.getMimeEncoder().encodeToString(data))));
    }

    @Test
    void whitespaceIsSkippedAndPaddingMayEndAnyGroup() throws IOException {
        byte[] a = {1, 2, 3, 4};
        byte[] b = {5};
        // VTK: the header and the blocks as two padded runs one after the other, with line breaks and indentation
        String text = "\n   " + Base64.getEncoder().encodeToString(a) + "\r\n\t" + Base64.getEncoder().encodeToString(b) + "  \n";
        assertArrayEquals(new byte[] {1, 2, 3, 4, 5}, all(Base64Stream.of(text)));
    }

    @Test
    void faultsSayWhatAndWhere() {
        assertFault("QUJD*QUJD", "not base64: '*' at character 5");
        assertFault("QU\u00e9D", "not base64: '\\u00e9' at character 3");
        assertFault("QU\u0001D", "not base64: '\\u0001' at character 3");
        assertFault("QUJDRA", "base64 text ends inside a group of four characters");
        assertFault("Q===", "misplaced base64 padding at character 2");
        assertFault("QU=D", "not base64: 'D' at character 4");
        // the ends of the ranges: NUL is a character, not the end; DEL and 0x80 are quoted by number
        assertFault("QU\u0000D", "not base64: '\\u0000' at character 3");
        assertFault("QU\u007fD", "not base64: '\\u007f' at character 3");
        assertFault("QU\u0080D", "not base64: '\\u0080' at character 3");
        assertFault("QU~D", "not base64: '~' at character 3");
    }

    private static void assertFault(String text, String message) {
        IOException e = assertThrows(IOException.class, () -> all(Base64Stream.of(text)));
        assertEquals(message, e.getMessage(), text);
    }
}
