package volvis;

/** The program's version, as the command line's --version and the window's About say it. */
public final class Version {
    /** The version number (the pom's, without its -SNAPSHOT). */
    public static final String NUMBER = "0.1";

    private Version() {
    }
}
