package volvis.io;

/** Receives the fraction of a load that is done, from 0 to 1. */
@FunctionalInterface
public interface LoadProgress {
    LoadProgress NONE = fraction -> { };

    void update(double fraction);
}
