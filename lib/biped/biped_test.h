/* Private test hooks of lib/biped (not installed). */
#ifndef NB_BIPED_TEST_H
#define NB_BIPED_TEST_H
#ifdef __cplusplus
extern "C" {
#endif
/* Routes Bullet's btAlignedAlloc through a counter (global; call before creating any biped). */
void nb_biped_test_count_bullet_allocs(void);
/* Bullet allocations counted since nb_biped_test_count_bullet_allocs. */
long nb_biped_test_bullet_allocs(void);
struct nb_biped;
/* Moves every segment up by dz metres (call before the first step: a drop test). */
void nb_biped_test_lift(struct nb_biped *b, double dz);
/* Makes segment s immovable (infinite mass, at rest): the waist pinned for a pendulum test. */
void nb_biped_test_pin(struct nb_biped *b, int segment);
/* Turns the servo of one DoF off for good: a passive axis (its limits stay). */
void nb_biped_test_free_dof(struct nb_biped *b, int dof);
/* Kinetic plus gravitational potential energy of the segments whose bits are set in mask, J. */
double nb_biped_test_energy(const struct nb_biped *b, unsigned mask);
#ifdef __cplusplus
}
#endif
#endif
