package volvis.gui;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertNull;

import org.junit.jupiter.api.Test;

/** The Save image prompt's answer, as users type sizes. */
class ImageSaverSizeTest {
    @Test
    void sizesAreReadInTheWaysUsersWriteThemSpacesAroundThemAllowed() {
        assertArrayEquals(new int[] {640, 480}, ImageSaver.parseSize("640 x 480"));
        // a leading space was refused: the split's first part was empty
        assertArrayEquals(new int[] {640, 480}, ImageSaver.parseSize(" 640 x 480 "));
        assertArrayEquals(new int[] {640, 480}, ImageSaver.parseSize("640X480"));
        assertArrayEquals(new int[] {640, 480}, ImageSaver.parseSize("640*480"));
        assertArrayEquals(new int[] {640, 480}, ImageSaver.parseSize("640, 480"));
        assertArrayEquals(new int[] {512, 512}, ImageSaver.parseSize("512"));
        assertNull(ImageSaver.parseSize("wide"));
        assertNull(ImageSaver.parseSize("640 x 480 x 3"));
        assertNull(ImageSaver.parseSize(""));
        // no digits at all (split gave no parts, and the prompt threw), a separator with no height, too many digits
        assertNull(ImageSaver.parseSize("x"));
        assertNull(ImageSaver.parseSize(" , "));
        assertNull(ImageSaver.parseSize("1024 x"));
        assertNull(ImageSaver.parseSize("99999999999 x 10"));
        assertArrayEquals(new int[] {640, 480}, ImageSaver.parseSize("640 480"));
    }
}
